// discontinuities as events: mod, floor, sign, abs, comparisons, min and max become held
// discrete states switched at roots
#pragma once

#include <bondsim/expr/expr.h>
#include <bondsim/expr/substitute.h>

#include <cstddef>
#include <functional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace bondsim::dae::compiler {

/// What a discrete state holds.
enum class EventKind {
  Mod,           ///< sector k of mod(a, b) = a - b k (C fmod: k = trunc(a/b)); bounds lo, hi
  Floor,         ///< k = floor(a)
  Sign,          ///< s = sign(a), held as +1 / 0 / -1 (0 while a stays at zero)
  Less,          ///< d = (a < b) as 0 / 1
  LessEqual,     ///< d = (a <= b) as 0 / 1
  Greater,       ///< d = (a > b) as 0 / 1
  GreaterEqual,  ///< d = (a >= b) as 0 / 1
  Kink,          ///< abs(a) in F: no held value, one root a at which the solver restarts
};

/// True for the kinds whose mode follows the sign of one switching function g (sign: g = a;
/// relations: g = a - b); their two roots are g - h and g + h with h the held band.
bool isSwitchKind(EventKind kind);

/// One discrete state with its arguments and root functions.
struct DiscreteEvent {
  EventKind kind;         ///< what it holds
  expr::Expr a;           ///< first argument (lowered)
  expr::Expr b;           ///< second argument (constant 0 when unused)
  std::string value;      ///< slot name of the held value
  std::string low;        ///< Mod only: slot name of the sector's lower bound (in units of b)
  std::string high;       ///< Mod only: slot name of the upper bound
  std::string band;       ///< sign and relations: slot name of the band h (0 unless g sticks at 0)
  std::string text;       ///< the operation as written, e.g. "v > 0", for messages
  std::string component;  ///< the component whose equation made it first
  std::size_t firstRoot;  ///< index of its first root function
  std::size_t roots;      ///< number of root functions (2 each)
};

/// True if e holds an operation whose derivative jumps or is unbounded: abs, or one of
/// `switchedSlots` (the held values of events whose switching functions read unknowns; a mode
/// switched by time alone is smooth in the unknowns and does not count). A square root counts
/// only through these: its argument reaches zero where the law is written to cross it
/// (sqrt(abs(e)), e >= 0 ? sqrt(e) : -sqrt(-e)); a plain sqrt(a) whose a stays positive (a
/// slider-crank's rod, sqrt(L^2 - r^2 sin(theta)^2)) is smooth.
bool hasKinks(const expr::Expr& e, const std::set<std::string>& switchedSlots);

/// The distinct non-constant arguments x of abs(x) in `residuals` (each a kink root).
std::vector<expr::Expr> absArguments(const std::vector<expr::Expr>& residuals);

/// Each event's held value as the direct expression it stands for (mod's k = trunc(a/b),
/// floor(a), sign(a), a < b, a > b), nested events resolved; `reduce` is applied to a and b.
expr::Substitution directValues(const std::vector<DiscreteEvent>& events,
                                const std::function<expr::Expr(const expr::Expr&)>& reduce);

/// Per event, true if `residuals` use its slots, directly or through a used event's arguments.
std::vector<bool> eventsUsedBy(const std::vector<DiscreteEvent>& events,
                               const std::vector<expr::Expr>& residuals,
                               const std::function<expr::Expr(const expr::Expr&)>& reduce);

/// Rewrites expressions, replacing each non-constant discontinuous operation by a held
/// discrete value; equal operations share one event. abs(a) stays as it is: it is continuous,
/// and evaluated exactly it never leaves the domain of sqrt or log on either side of a = 0.
class EventLowering {
 public:
  /// e with every discontinuity replaced; new events are attributed to `component`.
  expr::Expr lower(const expr::Expr& e, const std::string& component = "");
  /// The events made so far.
  const std::vector<DiscreteEvent>& events() const { return events_; }
  /// The root functions, in event order.
  const std::vector<expr::Expr>& roots() const { return roots_; }
  /// All discrete slot names (values and bounds), in order of creation.
  const std::vector<std::string>& slots() const { return slots_; }

 private:
  expr::Expr makeEvent(EventKind kind, const expr::Expr& a, const expr::Expr& b,
                       const expr::Expr& original, const std::string& component);
  std::string newSlot();

  std::vector<DiscreteEvent> events_;
  std::vector<expr::Expr> roots_;
  std::vector<std::string> slots_;
  std::unordered_map<const void*, std::pair<expr::Expr, expr::Expr>>
      memo_;                                             // node -> (node, result)
  std::string component_;                                // of the expression being lowered
  // original op node -> replacement, by structural hash
  std::unordered_multimap<std::size_t, std::pair<expr::Expr, expr::Expr>> made_;
};

}  // namespace bondsim::dae::compiler
