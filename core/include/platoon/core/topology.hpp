#pragma once
// Communication digraph (docs/model.md §1). Node 0 is the reference; vehicles are nodes 1..N.
// An edge {from j, to i} means i receives j's packets (a_ij = 1); from = 0 is pinning (b_i = 1).
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "platoon/core/names.hpp"

namespace platoon::core {

struct Edge {
  int from = 0, to = 1;
  bool operator==(const Edge&) const = default;
};

enum class TopologyKind : std::uint8_t {
  predecessor,
  leader_predecessor,
  bidirectional,
  explicit_edges,
  random
};
template <>
struct EnumNames<TopologyKind> {
  static constexpr std::pair<TopologyKind, std::string_view> values[] = {
      {TopologyKind::predecessor, "predecessor"},
      {TopologyKind::leader_predecessor, "leader-predecessor"},
      {TopologyKind::bidirectional, "bidirectional"},
      {TopologyKind::explicit_edges, "explicit"},
      {TopologyKind::random, "random"}};
};

// `random`: a random spanning tree rooted at node 0 (admissible by construction) plus extra
// edges and extra pinning edges, each with its probability; a pure function of the seed.
struct RandomTopologySpec {
  double extra_edge_probability = 0.2;
  double pin_probability = 0.2;
  std::uint64_t seed = 1;
  bool operator==(const RandomTopologySpec&) const = default;
};

struct TopologySpec {
  TopologyKind kind = TopologyKind::predecessor;
  std::vector<Edge> edges;  // explicit only
  RandomTopologySpec random;
  bool operator==(const TopologySpec&) const = default;
};

// The edge list a kind describes for n vehicles (validated by the Topology constructor).
std::vector<Edge> topology_edges(const TopologySpec& spec, int n);

class Topology {
 public:
  // Throws InputError (field "topology.edges") for out-of-range, self or duplicate edges.
  Topology(int vehicles, std::vector<Edge> edges);
  static Topology build(const TopologySpec& spec, int vehicles) {
    return Topology(vehicles, topology_edges(spec, vehicles));
  }

  int vehicles() const noexcept { return n_; }
  const std::vector<Edge>& edges() const noexcept { return edges_; }
  // O(degree): adjacency lists are built once in the constructor (10,000-vehicle platoons).
  const std::vector<int>& in_neighbours(int i) const {
    return in_[static_cast<std::size_t>(i)];
  }  // a_ij = 1, j ≥ 1
  const std::vector<int>& out_neighbours(int j) const {
    return out_[static_cast<std::size_t>(j)];
  }                                                                               // receivers of j
  bool pinned(int i) const { return pinned_[static_cast<std::size_t>(i)] != 0; }  // b_i = 1

  // Vehicles that node 0 cannot reach (Boost.Graph breadth-first search), ascending.
  std::vector<int> unreachable_from_reference() const;
  bool admissible() const { return unreachable_from_reference().empty(); }
  // Throws InputError naming every vehicle (AV<i>) that cannot reach node 0.
  void require_admissible() const;

  Eigen::MatrixXd adjacency() const;  // A (N×N, vehicles only)
  Eigen::MatrixXd laplacian() const;  // L = D − A
  Eigen::MatrixXd pinning() const;    // B = diag(b_i)
  Eigen::MatrixXd H() const { return laplacian() + pinning(); }

 private:
  int n_;
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> in_, out_;  // indexed by node id 0..N, ascending
  std::vector<char> pinned_;
};

}  // namespace platoon::core
