// writes the seed corpus of the ipc decoder target: one encoded message of each type (and a
// few edge cases) per file in the folder given, from encode() so that the seeds follow the
// protocol as built. Usage: fuzz_ipc_seeds <folder>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "bondsim/ipc/codec.h"

int main(int argc, char** argv) {
  namespace ipc = bondsim::ipc;
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_ipc_seeds <folder>\n");
    return 2;
  }
  const std::filesystem::path folder = argv[1];
  std::filesystem::create_directories(folder);
  const std::vector<std::pair<std::string, ipc::Message>> seeds = {
      {"hello",
       ipc::Hello{"robotino", 4242, {"base/wheel1", "base/wheel2"}, {"tip"}, "", "", 0.0, 0.0}},
      {"hello_empty", ipc::Hello{"", 1, {}, {}, "", "", 0.0, 0.0}},
      {"binding_ok", ipc::BindingReport{true, {}, {"joint arm/j3 is not driven"}}},
      {"binding_refused", ipc::BindingReport{false, {"unknown joint a/b", "unknown probe p"}, {}}},
      {"frame", ipc::Frame{3.25, {1.0, -2.5, 1e-300, 6.0221e23}, {}}},
      {"frame_empty", ipc::Frame{0.0, {}, {}}},
      {"reply", ipc::Reply{0.02, {{1.0, 2.0, 3.0}, {-0.5, 0.0, 1e-9}}}},
      {"bye", ipc::Bye{}},
  };
  for (const auto& [name, message] : seeds) {
    const auto bytes = ipc::encode(message);
    const std::filesystem::path file = folder / (name + ".bin");
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) {
      std::fprintf(stderr, "%s: cannot write\n", file.c_str());
      return 1;
    }
  }
  std::printf("wrote %zu seeds to %s\n", seeds.size(), folder.c_str());
  return 0;
}
