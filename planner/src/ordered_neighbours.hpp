#pragma once
// Nearest neighbours from OMPL's GNAT, in an order that depends on the tree
// alone (private to planner/). GNAT's answers are exact, but among nodes at one
// distance (a tree can hold several at one place: different times, altitudes)
// which it returns, and in what order, follows its pivots, and OMPL draws those
// from a seed that depends on how many OMPL generators the process made before
// (other threads' plans). Here equal distances are ordered by the nodes' ids
// (their creation order), and at the k-th distance every tie is considered.
// Only GNAT's k-nearest query is used, with more asked for than kept.

#include <algorithm>
#include <cstddef>
#include <vector>

#include <iostream>  // OMPL's GNAT header uses std::cout without including it
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

namespace soarsim::planner {

/// The k nearest to probe (fewer if the structure holds fewer), nearest first,
/// equal distances by id(node) ascending; distance(probe, node) is the
/// structure's own distance function and id a unique key per node.
template <class Node, class Distance, class Id>
void ordered_nearest_k(const ompl::NearestNeighborsGNATNoThreadSafety<Node*>& nn, Node* probe, std::size_t k,
                       const Distance& distance, const Id& id, std::vector<Node*>& out) {
  out.clear();
  if (k == 0 || nn.size() == 0) return;
  // Ask for more until the last one returned is clearly farther than the k-th
  // (or every node is in): then every node at the k-th distance is among them.
  // (Not a radius query at exactly that distance: GNAT prunes by the triangle
  // inequality in floating point, and may leave out a node lying on the radius;
  // the relative margin keeps the k-th distance off the pruning bound.)
  // GNAT returns them nearest first; each distance is computed once, here.
  thread_local std::vector<std::pair<double, Node*>> keyed;
  for (std::size_t asked = k + 1;; asked *= 2) {
    nn.nearestK(probe, asked, out);
    keyed.clear();
    for (Node* n : out) keyed.emplace_back(distance(probe, n), n);
    if (out.size() < asked) break;
    const double kth = keyed[k - 1].first;
    if (keyed.back().first > kth + 1e-9 * (1.0 + kth)) break;
  }
  // Equal distances (and only they) need ordering by id: sort only if any.
  const auto tied = std::adjacent_find(keyed.begin(), keyed.end(),
                                       [](const auto& a, const auto& b) { return !(a.first < b.first); });
  if (tied != keyed.end()) {
    std::sort(keyed.begin(), keyed.end(), [&](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : id(a.second) < id(b.second);
    });
  }
  out.resize(std::min(k, keyed.size()));
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = keyed[i].second;
}

/// The nearest to probe, the lowest id among equally near ones; nullptr if empty.
template <class Node, class Distance, class Id>
Node* ordered_nearest(const ompl::NearestNeighborsGNATNoThreadSafety<Node*>& nn, Node* probe,
                      const Distance& distance, const Id& id) {
  thread_local std::vector<Node*> one;
  ordered_nearest_k(nn, probe, 1, distance, id, one);
  return one.empty() ? nullptr : one.front();
}

}  // namespace soarsim::planner
