// fuzz target: the scene XML reader and the schema check. An input either throws a SceneError
// naming the source, or gives a valid document whose written text reads back, validates, and
// writes again to the same text.
#include <string>
#include <string_view>

#include "bondsim/scene/document_validator.h"
#include "bondsim/scene/xml_reader.h"
#include "bondsim/scene/xml_writer.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using bondsim::fuzz::fuzzCheck;
  namespace sc = bondsim::scene;
  const std::string source = "fuzz.xml";
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  std::string text;
  try {
    const sc::Document doc = sc::readString(xml, source);
    fuzzCheck(doc.root != nullptr, "a read document has a root");
    sc::validateDocument(doc);
    text = sc::writeString(*doc.root);
  } catch (const sc::SceneError& error) {
    const std::string what = error.what();
    fuzzCheck(error.file() == source, "a scene error names the file: " + what);
    fuzzCheck(!error.message().empty(), "a scene error says what is wrong: " + what);
    return 0;
  }
  try {
    const sc::Document again = sc::readString(text, source);
    sc::validateDocument(again);
    fuzzCheck(sc::writeString(*again.root) == text, "a written scene writes again the same");
  } catch (const sc::SceneError& error) {
    fuzzCheck(false, std::string("a written scene reads back: ") + error.what() + "\n" + text);
  }
  return 0;
}
