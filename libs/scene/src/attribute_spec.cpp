#include "bondsim/scene/attribute_spec.h"

#include <algorithm>

#include "bondsim/scene/values.h"

namespace bondsim::scene {

std::string_view valueTypeName(ValueType type) {
  switch (type) {
    case ValueType::Id:
      return "id";
    case ValueType::Name:
      return "name";
    case ValueType::Text:
      return "string";
    case ValueType::Number:
      return "double";
    case ValueType::PositiveNumber:
      return "positive double";
    case ValueType::UnitInterval:
      return "double in [0, 1]";
    case ValueType::Resolution:
      return "resolution";
    case ValueType::Vec3:
      return "vec3";
    case ValueType::Axis:
      return "axis";
    case ValueType::Size3:
      return "size";
    case ValueType::Colour:
      return "colour";
    case ValueType::Enum:
      return "enum";
    case ValueType::IdList:
      return "id list";
    case ValueType::Profile:
      return "profile";
    case ValueType::FilePath:
      return "file path";
  }
  return "unknown";
}

namespace {

bool isNameChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.';
}

bool validId(std::string_view v) {
  const auto n = parseInteger(v);
  return n && *n > 0;
}

std::string checkFilePath(std::string_view v) {
  if (v.empty()) return "expected a relative file path, got an empty value";
  if (v.front() == '/' || v.find('\\') != std::string_view::npos)
    return "expected a relative path with '/' separators, got '" + std::string(v) + "'";
  std::size_t start = 0;
  while (start <= v.size()) {
    const std::size_t end = std::min(v.find('/', start), v.size());
    const std::string_view part = v.substr(start, end - start);
    if (part.empty() || part == "..")
      return "path must not contain empty or '..' parts, got '" + std::string(v) + "'";
    start = end + 1;
  }
  return {};
}

}  // namespace

std::string AttributeSpec::validate(std::string_view value) const {
  const std::string quoted = "'" + std::string(value) + "'";
  switch (type) {
    case ValueType::Id:
      if (!validId(value)) return "expected a positive integer id, got " + quoted;
      return {};
    case ValueType::Name:
      if (value.empty() || !std::all_of(value.begin(), value.end(), isNameChar))
        return "expected a name of letters, digits, '_', '-' or '.', got " + quoted;
      return {};
    case ValueType::Text:
      return {};
    case ValueType::Number:
      if (!parseNumber(value)) return "expected a number, got " + quoted;
      return {};
    case ValueType::PositiveNumber: {
      const auto v = parseNumber(value);
      if (!v || *v <= 0.0) return "expected a positive number, got " + quoted;
      return {};
    }
    case ValueType::UnitInterval: {
      const auto v = parseNumber(value);
      if (!v || *v < 0.0 || *v > 1.0) return "expected a number in [0, 1], got " + quoted;
      return {};
    }
    case ValueType::Resolution: {
      const auto v = parseInteger(value);
      if (!v || *v < 3 || *v > 4096) return "expected an integer from 3 to 4096, got " + quoted;
      return {};
    }
    case ValueType::Vec3:
      if (!parseVec3(value)) return "expected three numbers 'x y z', got " + quoted;
      return {};
    case ValueType::Axis: {
      const auto v = parseVec3(value);
      if (!v) return "expected three numbers 'x y z', got " + quoted;
      if (v->x == 0.0 && v->y == 0.0 && v->z == 0.0) return "the axis must not be zero";
      if (!unitAxis(*v)) {
        return "the axis is too short to give a direction (its length must be at least " +
               formatNumber(kMinAxisLength) + "), got " + quoted;
      }
      return {};
    }
    case ValueType::Size3: {
      const auto v = parseVec3(value);
      if (!v || v->x <= 0.0 || v->y <= 0.0 || v->z <= 0.0)
        return "expected three positive numbers, got " + quoted;
      return {};
    }
    case ValueType::Colour:
      if (!parseColour(value))
        return "expected a colour name (e.g. 'steelblue') or 'r g b' in 0..1, got " + quoted;
      return {};
    case ValueType::Enum:
      if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
        std::string list;
        for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
        return "expected one of " + list + ", got " + quoted;
      }
      return {};
    case ValueType::IdList: {
      const auto list = parseNumberList(value);
      bool ok = list && !list->empty();
      std::size_t start = 0;
      // every item must itself be a valid id (no fractions)
      while (ok && start < value.size()) {
        const std::size_t s = value.find_first_not_of(" \t\n\r", start);
        if (s == std::string_view::npos) break;
        const std::size_t e = std::min(value.find_first_of(" \t\n\r", s), value.size());
        ok = validId(value.substr(s, e - s));
        start = e;
      }
      if (!ok) return "expected one or more positive integer ids, got " + quoted;
      return {};
    }
    case ValueType::Profile: {
      const auto list = parseNumberList(value);
      if (!list || list->size() < 4 || list->size() % 2 != 0)
        return "expected at least two 'r z' pairs, got " + quoted;
      for (std::size_t i = 0; i < list->size(); i += 2) {
        if ((*list)[i] < 0.0) return "profile radius must not be negative, got " + quoted;
      }
      return {};
    }
    case ValueType::FilePath:
      return checkFilePath(value);
  }
  return "unknown attribute type";
}

}  // namespace bondsim::scene
