#pragma once
// Sparse cell grid for neighbour search: only occupied cells are stored, in an open-addressing
// hash table, so memory and build time are O(members) however far apart the members are (a
// fragment thrown a millimetre from the block costs one cell, not a grid spanning the gap).
#include "core/Types.hpp"
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace spall {

class SpatialHash {
public:
  using Cell = std::array<std::int64_t, 3>;
  // Cell coordinates are clamped to +-kMaxCell: beyond that, cells merge at the bound, which
  // costs speed for absurdly distant members but never correctness (merged members stay adjacent).
  static constexpr std::int64_t kMaxCell = std::int64_t{1} << 40;

  // Builds the grid from the cell of each member p = 0..n-1; members of a cell are kept in
  // ascending p, so every traversal order is fixed by the input alone.
  void build(const std::vector<Cell>& cellOf);
  // The members of cell c (empty if unoccupied).
  std::span<const std::uint32_t> members(const Cell& c) const;
  // Calls f(m) for every member m of the 27 cells around q, cell by cell in a fixed order.
  template <class F> void forNeighbours(const Cell& q, F&& f) const {
    Neighbourhood(*this).forEach(q, f);
  }
  // forNeighbours for a sequence of centres, remembering the 27 cells of the last one: a centre
  // one cell further along x looks up 9 cells instead of 27 (the members of a lattice come in x
  // order, and the lookups, random accesses into the table, are the cost of a collider rebuild).
  class Neighbourhood {
  public:
    explicit Neighbourhood(const SpatialHash& g) : grid_(g) {}
    template <class F> void forEach(const Cell& q, F&& f) {
      moveTo(q);
      for (const auto& cell : cells_)
        for (std::uint32_t m : cell) f(m);
    }

  private:
    void moveTo(const Cell& q);
    const SpatialHash& grid_;
    std::array<std::span<const std::uint32_t>, 27> cells_; // dz, dy, dx ascending
    Cell centre_{};
    bool valid_ = false;
  };
  std::size_t occupiedCells() const { return keys_.size(); }
  std::size_t tableSlots() const { return slots_.size(); }
  // Checkpoint (core/StateIO.hpp): the grid of the last rebuild.
  template <class W> friend void write(W& w, const SpatialHash& g) {
    w.put(g.slots_, g.keys_, g.start_, g.members_);
  }
  template <class R> friend void read(R& r, SpatialHash& g) {
    r.get(g.slots_, g.keys_, g.start_, g.members_);
  }

private:
  static constexpr std::uint32_t kEmpty = ~std::uint32_t{0};
  std::size_t slotOf(const Cell& c) const; // the slot holding c, or the empty slot where it goes
  std::vector<std::uint32_t> slots_;       // hash slot -> cell number, or kEmpty
  std::vector<Cell> keys_;                 // cell number -> cell
  std::vector<std::uint32_t> start_;       // cell number -> first of its members (CSR)
  std::vector<std::uint32_t> members_;
};

// The cell of coordinate q (in cell units, relative to the grid origin); q must be finite.
std::int64_t cellCoordinate(double q);
// The cell holding point p in a grid of cell size `size` whose cell (0,0,0) starts at origin.
SpatialHash::Cell cellOf(const Vec3& p, const Vec3& origin, double size);

} // namespace spall
