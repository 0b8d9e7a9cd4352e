#include "platoon/core/topology.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/breadth_first_search.hpp>

#include "platoon/core/error.hpp"
#include "platoon/core/interrupt.hpp"
#include "platoon/core/noise.hpp"

namespace platoon::core {

namespace {

std::vector<Edge> random_edges(const RandomTopologySpec& r, int n) {
  auto draw = [&](std::uint64_t a, std::uint64_t b) {
    return counter_hash(r.seed, Stream::topology, a, b, static_cast<std::uint64_t>(n));
  };
  // A random order of the vehicles (Fisher–Yates); each one picks its parent among node 0 and
  // the vehicles before it, so node 0 reaches everyone: a spanning tree rooted at node 0.
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i + 1;
  for (int i = n - 1; i > 0; --i)
    std::swap(order[i], order[draw(0, i) % static_cast<std::uint64_t>(i + 1)]);
  std::vector<std::pair<int, int>> edges;  // (to, from): sorted by receiver below
  for (int k = 0; k < n; ++k) {
    const std::uint64_t pick = draw(1, k) % static_cast<std::uint64_t>(k + 1);
    edges.emplace_back(order[k], pick == 0 ? 0 : order[pick - 1]);
  }
  for (int i = 1; i <= n; ++i) {
    if (i % 256 == 0) throw_if_interrupted();  // 10^4 vehicles: 10^8 draws
    if (unit_uniform(draw(2, i)) < r.pin_probability) edges.emplace_back(i, 0);
    for (int j = 1; j <= n; ++j)
      if (j != i && unit_uniform(draw(3, static_cast<std::uint64_t>(i) * 1000003ULL + j)) <
                        r.extra_edge_probability)
        edges.emplace_back(i, j);
  }
  // Sorted and unique, as a std::set kept them (a tree edge may be drawn again), in a tenth of
  // the memory.
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<Edge> out;
  out.reserve(edges.size());
  for (auto [to, from] : edges) out.push_back({from, to});
  return out;
}

}  // namespace

std::vector<Edge> topology_edges(const TopologySpec& spec, int n) {
  std::vector<Edge> e;
  switch (spec.kind) {
    case TopologyKind::predecessor:
    case TopologyKind::leader_predecessor:
    case TopologyKind::bidirectional:
      for (int i = 1; i <= n; ++i) e.push_back({i - 1, i});
      if (spec.kind == TopologyKind::leader_predecessor)
        for (int i = 2; i <= n; ++i) e.push_back({0, i});
      if (spec.kind == TopologyKind::bidirectional)
        for (int i = 1; i < n; ++i) e.push_back({i + 1, i});
      return e;
    case TopologyKind::explicit_edges:
      return spec.edges;
    case TopologyKind::random:
      return random_edges(spec.random, n);
  }
  return e;
}

Topology::Topology(int vehicles, std::vector<Edge> edges) : n_(vehicles), edges_(std::move(edges)) {
  // The first edge that repeats an earlier one, found by sorting (a std::set of 10^6 edges took
  // seconds and a quarter of a GB): among equal edges in order of index, the second.
  std::size_t duplicate = edges_.size();
  {
    std::vector<std::pair<std::pair<int, int>, std::size_t>> keyed(edges_.size());
    for (std::size_t k = 0; k < edges_.size(); ++k) keyed[k] = {{edges_[k].from, edges_[k].to}, k};
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t k = 1; k < keyed.size(); ++k)
      if (keyed[k].first == keyed[k - 1].first && (k < 2 || keyed[k - 2].first != keyed[k].first))
        duplicate = std::min(duplicate, keyed[k].second);
  }
  for (std::size_t k = 0; k < edges_.size(); ++k) {
    const Edge& e = edges_[k];
    const auto f = [k] { return "topology.edges[" + std::to_string(k) + "]"; };
    if (e.from < 0 || e.from > n_)
      throw InputError(f() + ".from", "must be a node id in [0, " + std::to_string(n_) + "], got " +
                                          std::to_string(e.from));
    if (e.to < 1 || e.to > n_)
      throw InputError(f() + ".to", "must be a vehicle id in [1, " + std::to_string(n_) +
                                        "], got " + std::to_string(e.to));
    if (e.from == e.to)
      throw InputError(f(), "self-loop on AV" + std::to_string(e.to) + " is not allowed");
    if (k == duplicate)
      throw InputError(f(),
                       "duplicate edge " + std::to_string(e.from) + " -> " + std::to_string(e.to));
  }
  const auto nodes = static_cast<std::size_t>(n_) + 1;
  in_.assign(nodes, {});
  out_.assign(nodes, {});
  pinned_.assign(nodes, 0);
  for (const Edge& e : edges_) {
    if (e.from == 0)
      pinned_[static_cast<std::size_t>(e.to)] = 1;
    else
      in_[static_cast<std::size_t>(e.to)].push_back(e.from);
    out_[static_cast<std::size_t>(e.from)].push_back(e.to);
  }
  for (auto& v : in_) std::sort(v.begin(), v.end());
  for (auto& v : out_) std::sort(v.begin(), v.end());
}

std::vector<int> Topology::unreachable_from_reference() const {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  Graph g(static_cast<std::size_t>(n_) + 1);
  for (const Edge& e : edges_)
    boost::add_edge(static_cast<std::size_t>(e.from), static_cast<std::size_t>(e.to), g);
  std::vector<boost::default_color_type> color(boost::num_vertices(g), boost::white_color);
  boost::breadth_first_search(g, boost::vertex(0, g),
                              boost::color_map(boost::make_iterator_property_map(
                                  color.begin(), boost::get(boost::vertex_index, g))));
  std::vector<int> r;
  for (int i = 1; i <= n_; ++i)
    if (color[static_cast<std::size_t>(i)] == boost::white_color) r.push_back(i);
  return r;
}

void Topology::require_admissible() const {
  const std::vector<int> bad = unreachable_from_reference();
  if (bad.empty()) return;
  std::string names;
  for (int i : bad) names += (names.empty() ? "" : ", ") + std::string("AV") + std::to_string(i);
  throw InputError(
      "topology",
      "not admissible: no directed spanning tree rooted at node 0; node 0 cannot reach " + names);
}

Eigen::MatrixXd Topology::adjacency() const {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n_, n_);
  for (const Edge& e : edges_)
    if (e.from != 0) A(e.to - 1, e.from - 1) = 1.0;
  return A;
}

Eigen::MatrixXd Topology::laplacian() const {
  const Eigen::MatrixXd A = adjacency();
  Eigen::MatrixXd L = -A;
  L.diagonal() += A.rowwise().sum();
  return L;
}

Eigen::MatrixXd Topology::pinning() const {
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n_, n_);
  for (const Edge& e : edges_)
    if (e.from == 0) B(e.to - 1, e.to - 1) = 1.0;
  return B;
}

}  // namespace platoon::core
