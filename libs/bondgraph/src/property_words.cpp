#include "bondsim/bondgraph/property_words.h"

#include <sstream>

namespace bondsim::bondgraph {

std::vector<std::string> propertyWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace bondsim::bondgraph
