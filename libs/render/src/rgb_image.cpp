#include "bondsim/render/rgb_image.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "bondsim/files/atomic_file.h"

namespace bondsim::render {

RgbImage::RgbImage(int width, int height)
    : width_(width), height_(height), bytes_(static_cast<size_t>(width) * height * 3, 0) {
  if (width < 0 || height < 0) throw std::invalid_argument("RgbImage: negative size");
}

Rgb RgbImage::pixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) {
    throw std::out_of_range("RgbImage::pixel: (" + std::to_string(x) + ", " + std::to_string(y) +
                            ") outside " + std::to_string(width_) + "x" + std::to_string(height_));
  }
  const size_t i = (static_cast<size_t>(y) * width_ + x) * 3;
  return {bytes_[i], bytes_[i + 1], bytes_[i + 2]};
}

void RgbImage::setPixel(int x, int y, Rgb colour) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) {
    throw std::out_of_range("RgbImage::setPixel: outside the image");
  }
  const size_t i = (static_cast<size_t>(y) * width_ + x) * 3;
  bytes_[i] = colour.r;
  bytes_[i + 1] = colour.g;
  bytes_[i + 2] = colour.b;
}

int channelDistance(Rgb a, Rgb b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

void writePng(const RgbImage& image, const std::filesystem::path& file) {
  // vtk images have row 0 at the bottom
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width(), image.height(), 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(data->GetScalarPointer());
  const size_t row = static_cast<size_t>(image.width()) * 3;
  for (int y = 0; y < image.height(); ++y) {
    std::copy_n(image.bytes().data() + y * row, row, dst + (image.height() - 1 - y) * row);
  }
  vtkNew<vtkPNGWriter> writer;
  writer->WriteToMemoryOn();
  writer->SetInputData(data);
  writer->Write();
  vtkUnsignedCharArray* png = writer->GetResult();
  if (writer->GetErrorCode() != 0 || png == nullptr) {
    throw std::runtime_error(file.string() + ": could not encode the PNG");
  }
  // never half a file, and never over a directory, FIFO or device
  files::writeFileAtomically(file,
                             std::string_view(reinterpret_cast<const char*>(png->GetPointer(0)),
                                              static_cast<std::size_t>(png->GetNumberOfValues())));
}

RgbImage readPng(const std::filesystem::path& file) {
  vtkNew<vtkPNGReader> reader;
  if (!std::filesystem::exists(file) || reader->CanReadFile(file.string().c_str()) == 0) {
    throw std::runtime_error(file.string() + ": not a readable PNG file");
  }
  reader->SetFileName(file.string().c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  const int comps = data->GetNumberOfScalarComponents();
  if (data->GetScalarType() != VTK_UNSIGNED_CHAR || comps < 3) {
    throw std::runtime_error(file.string() + ": only 8-bit RGB/RGBA PNG files are supported");
  }
  RgbImage image(dims[0], dims[1]);
  const auto* src = static_cast<const unsigned char*>(data->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y) {
    for (int x = 0; x < dims[0]; ++x) {
      const unsigned char* p = src + (static_cast<size_t>(dims[1] - 1 - y) * dims[0] + x) * comps;
      image.setPixel(x, y, {p[0], p[1], p[2]});
    }
  }
  return image;
}

}  // namespace bondsim::render
