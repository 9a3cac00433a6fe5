// The indexed heap under random pushes, key changes both ways, removals and
// pops, against an ordered reference; its positions in a ZeroedArray, as the
// searches keep them (zero bytes: no cell in the heap).
#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <set>
#include <vector>

#include "alphanav/planner_core/indexed_heap.hpp"
#include "alphanav/planner_core/zeroed_array.hpp"

using namespace alphanav::planner_core;

TEST_CASE("the indexed heap pops in key order through updates and removals") {
  std::mt19937 rng(3);
  constexpr std::uint32_t kCells = 500;
  for (int round = 0; round < 20; ++round) {
    ZeroedArray<std::int32_t> pos;
    pos.reset(kCells);
    IndexedHeap heap({pos.data()});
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

TEST_CASE("a ZeroedArray starts as zero bytes, and reset() drops what was written") {
  struct Cell3 {
    double g;
    std::uint32_t a, b;
  };
  ZeroedArray<Cell3> cells;
  CHECK(cells.size() == 0);
  cells.reset(1u << 20);  // large: fresh pages from the OS
  REQUIRE(cells.size() == (1u << 20));
  for (std::size_t i = 0; i < cells.size(); i += 4099) CHECK((cells[i].g == 0.0 && cells[i].a == 0 && cells[i].b == 0));
  cells[7] = {1.5, 2, 3};
  cells[cells.size() - 1].a = 9;
  cells.reset(100);  // small: from the heap, where calloc clears what it reuses
  for (const Cell3& c : cells) CHECK((c.g == 0.0 && c.a == 0 && c.b == 0));
  cells.reset(0);
  CHECK(cells.size() == 0);
  CHECK(cells.data() == nullptr);
}
