// fuzz target: the expression parser. Text either fails with a ParseError whose column lies in
// the text (or just past it), or parses to a tree that prints to text which parses back and
// prints the same; the tree then goes through simplify() and differentiate() by `x`.
#include <stdexcept>
#include <string>
#include <string_view>

#include "bondsim/expr/derivative.h"
#include "bondsim/expr/parser.h"
#include "bondsim/expr/printer.h"
#include "bondsim/expr/simplify.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using bondsim::fuzz::fuzzCheck;
  namespace ex = bondsim::expr;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  ex::Expr tree;
  try {
    tree = ex::parse(text);
  } catch (const ex::ParseError& error) {
    const std::string what = error.what();
    fuzzCheck(error.column() >= 1 && static_cast<std::size_t>(error.column()) <= size + 1,
              "a parse error's column lies in the text: " + what);
    fuzzCheck(!error.reason().empty(), "a parse error gives a reason: " + what);
    return 0;
  }
  const std::string printed = ex::toString(tree);
  ex::Expr reread;
  try {
    reread = ex::parse(printed);
  } catch (const ex::ParseError& error) {
    fuzzCheck(false, "printed text parses back: \"" + printed + "\": " + error.what());
  }
  fuzzCheck(ex::toString(reread) == printed, "printed text prints the same: " + printed);
  try {
    const ex::Expr simple = ex::simplify(tree);
    // the derivative is a shared tree: printing it whole may be exponential in its size, so it
    // is only built (every model's Jacobian is built the same way, never printed)
    (void)ex::differentiate(simple, "x");
  } catch (const std::length_error&) {
    // a tree deeper than kMaxExprDepth is refused by the recursive passes, by design
  }
  return 0;
}
