// fuzz target: the STL reader (ASCII and binary). An input either throws a SceneError naming the
// source, or gives a mesh whose binary STL bytes read back to a mesh with the same bytes.
#include <string>
#include <string_view>

#include "bondsim/scene/scene_error.h"
#include "bondsim/scene/stl_mesh.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using bondsim::fuzz::fuzzCheck;
  namespace sc = bondsim::scene;
  const std::string source = "fuzz.stl";
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::string binary;
  try {
    const sc::Mesh mesh = sc::parseStl(bytes, source);
    binary = sc::binaryStlBytes(mesh, "fuzz");
  } catch (const sc::SceneError& error) {
    const std::string what = error.what();
    fuzzCheck(error.file() == source, "an STL error names the file: " + what);
    fuzzCheck(!error.message().empty(), "an STL error says what is wrong: " + what);
    return 0;
  }
  try {
    const sc::Mesh again = sc::parseStl(binary, source);
    fuzzCheck(sc::binaryStlBytes(again, "fuzz") == binary, "written STL bytes read back the same");
  } catch (const sc::SceneError& error) {
    fuzzCheck(false, std::string("written STL bytes read back: ") + error.what());
  }
  return 0;
}
