// locale independent parsing and formatting of attribute values
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bondsim/scene/geometry_types.h"

namespace bondsim::scene {

/// a double in the shortest form that reads back exactly ("0.1", "-2", "1e-07"); never locale
/// dependent
std::string formatNumber(double value);
/// "x y z" with formatNumber for each component
std::string formatVec3(const Vec3& v);
/// parses a whole string as a finite double (C syntax, '.' decimal point); nullopt when invalid
std::optional<double> parseNumber(std::string_view text);
/// parses a whole string as a decimal integer; nullopt when invalid or out of range
std::optional<long long> parseInteger(std::string_view text);
/// parses whitespace-separated finite numbers; nullopt when any item is not a number
std::optional<std::vector<double>> parseNumberList(std::string_view text);
/// parses exactly three numbers "x y z"; nullopt otherwise
std::optional<Vec3> parseVec3(std::string_view text);
/// the shortest axis accepted: below this length (e.g. "1e-200 0 0") an axis gives no reliable
/// direction, so it is refused rather than left unnormalised
inline constexpr double kMinAxisLength = 1e-9;
/// `axis` scaled to length 1 (its length computed without overflow or underflow), or nullopt if
/// that length is below kMinAxisLength or not finite
std::optional<Vec3> unitAxis(const Vec3& axis);
/// parses a colour: a CSS/X11 name (case-insensitive, e.g. "steelblue") or "r g b" in 0..1
std::optional<Colour> parseColour(std::string_view text);
/// the CSS/X11 colour names known to parseColour, sorted
const std::vector<std::string>& colourNames();

}  // namespace bondsim::scene
