// a small owner of one Graphviz graph and its dot layout (private to libs/diagram)
#pragma once

#include <graphviz/gvc.h>

#include <string>
#include <vector>

#include "bondsim/bondgraph/model.h"

namespace bondsim::diagram::detail {

/// A box in Graphviz points (1/72 inch; here 1 canvas unit), y up.
struct Box {
  double left = 0.0;    ///< smallest x
  double bottom = 0.0;  ///< smallest y
  double right = 0.0;   ///< largest x
  double top = 0.0;     ///< largest y
};

/// A directed Graphviz graph laid out by `dot`; owns the context, the graph and the layout.
class Graph {
 public:
  /// An empty directed graph; throws std::runtime_error when Graphviz cannot start.
  Graph();
  ~Graph();
  Graph(const Graph&) = delete;
  Graph& operator=(const Graph&) = delete;
  /// Sets a graph attribute, e.g. ("rankdir", "LR").
  void set(const char* name, const std::string& value);
  /// A fixed-size box node, `width` x `height` canvas units.
  Agnode_t* addBox(const std::string& name, double width, double height);
  /// Puts `node` into the rank "min" or "max" (the first or last column).
  void putInRank(Agnode_t* node, const char* rank);
  /// An edge with compass ports ("" = none) and a weight (higher is shorter and straighter).
  Agedge_t* addEdge(Agnode_t* from, Agnode_t* to, const std::string& name,
                    const std::string& fromPort, const std::string& toPort, int weight);
  /// Runs dot; throws std::runtime_error with Graphviz's message when it fails.
  void layout();
  /// The drawing's bounding box.
  Box boundingBox() const;
  /// A node's centre.
  bondgraph::Point nodeCentre(Agnode_t* node) const;
  /// A node's box.
  Box nodeBox(Agnode_t* node) const;
  /// The inner corners of an edge's routed polyline, from its tail to its head, y up.
  std::vector<bondgraph::Point> edgeCorners(Agedge_t* edge) const;

 private:
  GVC_t* context_ = nullptr;
  Agraph_t* graph_ = nullptr;
  bool laidOut_ = false;
  std::vector<Agraph_t*> ranks_;
};

}  // namespace bondsim::diagram::detail
