#include "stl_ascii.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "bondsim/scene/scene_error.h"

namespace bondsim::scene::detail {

namespace {

// whitespace tokenizer over ASCII STL that knows the current line
class Tokens {
 public:
  Tokens(std::string_view text, const std::string& source) : text_(text), source_(source) {}
  bool next(std::string_view& out) {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= text_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    out = text_.substr(start, pos_ - start);
    return true;
  }
  void skipLine() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  std::string_view expectAny() {
    std::string_view t;
    if (!next(t)) fail("unexpected end of file");
    return t;
  }
  void expect(std::string_view word) {
    const std::string_view t = expectAny();
    if (t != word) fail("expected '" + std::string(word) + "', got '" + std::string(t) + "'");
  }
  double number() {
    const std::string_view t = expectAny();
    double v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v))
      fail("expected a number, got '" + std::string(t) + "'");
    // STL stores float32: a larger value would turn into inf when the mesh is written
    if (std::abs(v) > std::numeric_limits<float>::max())
      fail("number out of the float range of STL: '" + std::string(t) + "'");
    return v;
  }
  Vec3 vec() {
    const double x = number();
    const double y = number();
    return {x, y, number()};
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw SceneError(source_, line_, "ASCII STL: " + message);
  }

 private:
  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

Mesh parseAsciiStl(std::string_view text, const std::string& source) {
  Tokens tok(text, source);
  Mesh mesh;
  tok.expect("solid");
  tok.skipLine();  // the solid's name may contain spaces
  for (;;) {
    const std::string_view word = tok.expectAny();
    if (word == "endsolid") break;
    if (word != "facet")
      tok.fail("expected 'facet' or 'endsolid', got '" + std::string(word) + "'");
    tok.expect("normal");
    Triangle t;
    t.normal = tok.vec();
    tok.expect("outer");
    tok.expect("loop");
    for (Vec3& v : t.vertices) {
      tok.expect("vertex");
      v = tok.vec();
    }
    tok.expect("endloop");
    tok.expect("endfacet");
    mesh.triangles.push_back(t);
  }
  return mesh;
}

}  // namespace bondsim::scene::detail
