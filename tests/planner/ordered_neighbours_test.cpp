// planner/src/ordered_neighbours.hpp: GNAT's neighbours in an order that
// depends on the nodes alone, on trees full of nodes at one place.

#include "ordered_neighbours.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <vector>

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/random.hpp"

namespace soarsim::planner {
namespace {

struct Point {
  Vec2 p = Vec2::Zero();
  std::size_t id = 0;
};

double distance(const Point* a, const Point* b) { return (a->p - b->p).norm(); }
std::size_t id(const Point* a) { return a->id; }

/// Nodes and the GNAT over them, as a planner's tree.
template <class Node>
struct Tree {
  template <class Distance>
  explicit Tree(const Distance& d) {
    nn.setDistanceFunction(d);
  }
  void add(const Node& n) {
    nodes.push_back(std::make_unique<Node>(n));
    nn.add(nodes.back().get());
  }
  std::vector<std::unique_ptr<Node>> nodes;
  ompl::NearestNeighborsGNATNoThreadSafety<Node*> nn;
};

/// The k nearest by brute force, equal distances by id.
template <class Node, class Distance>
std::vector<Node*> brute_nearest(std::vector<std::unique_ptr<Node>>& nodes, const Node& probe, std::size_t k,
                                 const Distance& d) {
  std::vector<Node*> all;
  for (auto& n : nodes) all.push_back(n.get());
  std::sort(all.begin(), all.end(), [&](const Node* a, const Node* b) {
    const double da = d(&probe, a), db = d(&probe, b);
    return da != db ? da < db : a->id < b->id;
  });
  all.resize(std::min(k, all.size()));
  return all;
}

/// ordered_nearest_k from nn, for each k, against brute force over nodes.
template <class Node, class Distance, class Id>
void expect_as_brute_force(const ompl::NearestNeighborsGNATNoThreadSafety<Node*>& nn,
                           std::vector<std::unique_ptr<Node>>& nodes, Node& probe,
                           std::initializer_list<std::size_t> ks, const Distance& d, const Id& id, int q) {
  for (const std::size_t k : ks) {
    std::vector<Node*> got;
    ordered_nearest_k(nn, &probe, k, d, id, got);
    EXPECT_EQ(got, brute_nearest(nodes, probe, k, d)) << "probe " << q << ", k " << k;
  }
}

TEST(OrderedNeighbours, TiesGoByIdWhateverTheTreeAndTheKthPlaceHoldsEveryTie) {
  // 3,000 points on a 12 x 12 lattice (about 20 at each place), probes on the
  // lattice and between: ties at every distance, across the k-th place too.
  RandomStream rng(5, "test.ordered_neighbours");
  Tree<Point> tree(distance);
  for (std::size_t i = 0; i < 3000; ++i) {
    const auto lattice = [&] { return 10.0 * static_cast<double>(rng.uniform_index(12)); };
    const double x = lattice();
    tree.add(Point{Vec2(x, lattice()), i});
  }
  for (int q = 0; q < 300; ++q) {
    Point probe{Vec2(5.0 * static_cast<double>(rng.uniform_index(25)), 5.0 * static_cast<double>(rng.uniform_index(25))),
                0};
    expect_as_brute_force(tree.nn, tree.nodes, probe, {1, 7, 30}, distance, id, q);
    EXPECT_EQ(ordered_nearest(tree.nn, &probe, distance, id), brute_nearest(tree.nodes, probe, 1, distance).front());
  }
}

/// A joint state of three UAVs, as the joint RRT's tree holds: its distance is
/// the sum of theirs.
struct Joint {
  std::array<Vec2, 3> p{};
  std::size_t id = 0;
};

double joint_distance(const Joint* a, const Joint* b) {
  double d = 0.0;
  for (std::size_t k = 0; k < 3; ++k) d += (a->p[k] - b->p[k]).norm();
  return d;
}
std::size_t joint_id(const Joint* a) { return a->id; }

TEST(OrderedNeighbours, EveryTieAtTheKthPlaceOfAJointTreeIsFound) {
  // Random joint states, each at one place four times over; random probes. A
  // radius query at exactly the tie's distance lost nodes here (stress mission
  // 194 of seed 1 then took a nearest that did not exist).
  RandomStream rng(11, "test.ordered_neighbours.joint");
  Tree<Joint> tree(joint_distance);
  for (std::size_t i = 0; i < 2000; ++i) {
    Joint j;
    if (i % 4 == 0) {
      for (Vec2& p : j.p) p = Vec2(rng.uniform(0.0, 1500.0), rng.uniform(0.0, 1500.0));
    } else {
      j.p = tree.nodes.back()->p;
    }
    j.id = i;
    tree.add(j);
  }
  for (int q = 0; q < 300; ++q) {
    Joint probe;
    for (Vec2& p : probe.p) p = Vec2(rng.uniform(0.0, 1500.0), rng.uniform(0.0, 1500.0));
    expect_as_brute_force(tree.nn, tree.nodes, probe, {1, 6}, joint_distance, joint_id, q);
  }
}

TEST(OrderedNeighbours, AnEmptyTreeHasNoNearest) {
  ompl::NearestNeighborsGNATNoThreadSafety<Point*> nn;
  nn.setDistanceFunction(distance);
  Point probe;
  std::vector<Point*> got{&probe};
  ordered_nearest_k(nn, &probe, 3, distance, id, got);
  EXPECT_TRUE(got.empty());
  EXPECT_EQ(ordered_nearest(nn, &probe, distance, id), nullptr);
}

}  // namespace
}  // namespace soarsim::planner
