// fuzz target: the bond-graph file reader (.bgm models and .bgc components). An input is read
// as a model and as a component; each read either throws a ModelError naming the source, or
// gives a model whose written text reads back and writes again to the same text.
#include <string>
#include <string_view>

#include "bondsim/bondgraph/model_io.h"
#include "fuzz_target.h"

namespace {

using bondsim::fuzz::fuzzCheck;
namespace bg = bondsim::bondgraph;

const std::string kSource = "fuzz.bgm";

void checkError(const bg::ModelError& error) {
  const std::string what = error.what();
  fuzzCheck(what.starts_with(kSource + ":"), "a model error names the file: " + what);
  fuzzCheck(!error.message().empty(), "a model error says what is wrong: " + what);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  try {
    const bg::Model model = bg::readModelString(xml, kSource);
    const std::string text = bg::writeModelString(model);
    const std::string again = bg::writeModelString(bg::readModelString(text, kSource));
    fuzzCheck(again == text, "a written model reads back to the same text");
  } catch (const bg::ModelError& error) {
    checkError(error);
  }
  try {
    const bg::ComponentDefinition definition = bg::readComponentString(xml, kSource);
    const std::string text = bg::writeComponentString(definition);
    const std::string again = bg::writeComponentString(bg::readComponentString(text, kSource));
    fuzzCheck(again == text, "a written component reads back to the same text");
  } catch (const bg::ModelError& error) {
    checkError(error);
  }
  return 0;
}
