// The indexed heap under random pushes, key changes both ways, removals and
// pops, against an ordered reference.
#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <set>
#include <vector>

#include "alphanav/planner_core/indexed_heap.hpp"

using namespace alphanav::planner_core;

TEST_CASE("the indexed heap pops in key order through updates and removals") {
  std::mt19937 rng(3);
  constexpr std::uint32_t kCells = 500;
  for (int round = 0; round < 20; ++round) {
    std::vector<std::int32_t> pos(kCells, IndexedHeap::kNotInHeap);
    IndexedHeap heap({pos.data(), 1});
    std::map<std::uint32_t, Key> in;  // the reference: cell -> key
    std::uniform_int_distribution<std::uint32_t> cell(0, kCells - 1);
    std::uniform_int_distribution<int> op(0, 9), k(0, 40);  // few distinct keys: many ties
    auto smallest = [&] {
      Key best{INFINITY, INFINITY};
      for (const auto& [c, key] : in)
        if (key < best) best = key;
      return best;
    };
    for (int step = 0; step < 3000; ++step) {
      const std::uint32_t c = cell(rng);
      const Key key{static_cast<double>(k(rng)), static_cast<double>(k(rng) % 3)};
      const int o = op(rng);
      if (o < 4) {
        heap.push_or_update(c, key);
        in[c] = key;
      } else if (o < 6 && in.count(c)) {
        heap.remove(c);
        in.erase(c);
      } else if (o < 8 && !in.empty()) {
        const Key top = heap.top_key();
        const Key expected = smallest();
        REQUIRE((!(top < expected) && !(expected < top)));
        const std::uint32_t popped = heap.pop();
        REQUIRE(in.count(popped) == 1);
        const Key had = in[popped];
        CHECK((!(had < top) && !(top < had)));
        in.erase(popped);
      }
      REQUIRE(heap.size() == in.size());
      REQUIRE(heap.contains(c) == (in.count(c) == 1));
    }
    // Drained in order, every position left cleared.
    Key last{-INFINITY, -INFINITY};
    while (!heap.empty()) {
      const Key top = heap.top_key();
      CHECK_FALSE(top < last);
      last = top;
      in.erase(heap.pop());
    }
    CHECK(in.empty());
    for (const auto p : pos) CHECK(p == IndexedHeap::kNotInHeap);
  }
}
