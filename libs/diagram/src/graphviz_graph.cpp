#include "graphviz_graph.h"

#include <locale.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace bondsim::diagram::detail {

using bondgraph::Point;

namespace {

std::string messages;  // Graphviz's errors and warnings of the current layout

int collect(char* text) {
  messages += text;
  return 0;
}

std::string number(double value) {
  char text[32];
  const auto r = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, 3);
  return std::string(text, r.ptr);
}

char* chars(const std::string& s) {
  return const_cast<char*>(s.c_str());
}

void set(void* object, const char* name, const std::string& value) {
  agsafeset(object, const_cast<char*>(name), chars(value), const_cast<char*>(""));
}

// Graphviz reads numbers with strtod: keep the C locale's decimal point while it works
class CNumbers {
 public:
  CNumbers() : c_(newlocale(LC_NUMERIC_MASK, "C", nullptr)), old_(uselocale(c_)) {}
  ~CNumbers() {
    uselocale(old_);
    freelocale(c_);
  }
  CNumbers(const CNumbers&) = delete;
  CNumbers& operator=(const CNumbers&) = delete;

 private:
  locale_t c_;
  locale_t old_;
};

double distance(Point a, Point b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace

Graph::Graph() {
  messages.clear();
  agseterrf(collect);
  context_ = gvContext();
  if (context_ == nullptr) throw std::runtime_error("Graphviz could not start");
  Agdesc_t directed = Agdirected;
  graph_ = agopen(const_cast<char*>("diagram"), directed, nullptr);
}

Graph::~Graph() {
  if (laidOut_) gvFreeLayout(context_, graph_);
  agclose(graph_);
  gvFreeContext(context_);
  agseterrf(nullptr);
}

void Graph::set(const char* name, const std::string& value) {
  detail::set(graph_, name, value);
}

Agnode_t* Graph::addBox(const std::string& name, double width, double height) {
  Agnode_t* n = agnode(graph_, chars(name), 1);
  detail::set(n, "shape", "box");
  detail::set(n, "fixedsize", "true");
  detail::set(n, "label", "");
  detail::set(n, "width", number(width / 72.0));
  detail::set(n, "height", number(height / 72.0));
  return n;
}

void Graph::putInRank(Agnode_t* node, const char* rank) {
  const std::string name = std::string("rank_") + rank;
  Agraph_t* sub = agsubg(graph_, chars(name), 1);
  detail::set(sub, "rank", rank);
  agsubnode(sub, node, 1);
}

Agedge_t* Graph::addEdge(Agnode_t* from, Agnode_t* to, const std::string& name,
                         const std::string& fromPort, const std::string& toPort, int weight) {
  Agedge_t* e = agedge(graph_, from, to, chars(name), 1);
  if (!fromPort.empty()) detail::set(e, "tailport", fromPort);
  if (!toPort.empty()) detail::set(e, "headport", toPort);
  detail::set(e, "weight", std::to_string(weight));
  detail::set(e, "arrowhead", "none");
  return e;
}

void Graph::layout() {
  const CNumbers c;
  if (gvLayout(context_, graph_, "dot") != 0)
    throw std::runtime_error("Graphviz's dot layout failed" +
                             (messages.empty() ? std::string() : ": " + messages));
  laidOut_ = true;
}

Box Graph::boundingBox() const {
  const boxf b = GD_bb(graph_);
  return {b.LL.x, b.LL.y, b.UR.x, b.UR.y};
}

Point Graph::nodeCentre(Agnode_t* node) const {
  return {ND_coord(node).x, ND_coord(node).y};
}

Box Graph::nodeBox(Agnode_t* node) const {
  const Point c = nodeCentre(node);
  const double w = ND_width(node) * 36.0, h = ND_height(node) * 36.0;  // inches to half points
  return {c.x - w, c.y - h, c.x + w, c.y + h};
}

std::vector<Point> Graph::edgeCorners(Agedge_t* edge) const {
  std::vector<Point> path;
  const splines* spl = ED_spl(edge);
  if (spl == nullptr || spl->size < 1) return path;
  for (int b = 0; b < spl->size; ++b)
    for (int i = 0; i < spl->list[b].size; ++i) {
      const Point p{spl->list[b].list[i].x, spl->list[b].list[i].y};
      if (path.empty() || distance(path.back(), p) > 0.5) path.push_back(p);
    }
  if (path.size() < 3) return {};
  if (distance(path.front(), nodeCentre(aghead(edge))) <
      distance(path.front(), nodeCentre(agtail(edge))))
    std::reverse(path.begin(), path.end());
  // the inner points, without those on a straight line between their neighbours
  std::vector<Point> corners;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const Point a = corners.empty() ? path.front() : corners.back(), p = path[i], b = path[i + 1];
    const double cross = (p.x - a.x) * (b.y - a.y) - (p.y - a.y) * (b.x - a.x);
    // keep p when it lies more than half a unit off the line from a to b
    if (std::abs(cross) > 0.5 * distance(a, b)) corners.push_back(p);
  }
  return corners;
}

}  // namespace bondsim::diagram::detail
