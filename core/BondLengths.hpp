#pragma once
// The rest lengths b0 of the bonds (docs/model.md §3): a table of the distinct values and a 16-bit
// index per bond. A lattice block has three (a, a sqrt 2, a sqrt 3), so a bond costs 2 B instead of
// 8; a packing with more distinct lengths than the index holds (one per bond, from a particle
// file) keeps plain doubles. Values come back exactly as stored.
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace spall {

class BondLengths {
public:
  double operator[](std::size_t k) const { return plain_.empty() ? table_[index_[k]] : plain_[k]; }
  std::size_t size() const { return plain_.empty() ? index_.size() : plain_.size(); }
  void push_back(double length);
  void reserve(std::size_t n) { index_.reserve(n); }
  std::size_t memoryBytes() const; // allocated
  // Bond k's entry among the distinct lengths, of entries() (only while indexed()).
  bool indexed() const { return plain_.empty(); }
  std::uint16_t entry(std::size_t k) const { return index_[k]; }
  std::size_t entries() const { return table_.size(); }

  // Checkpoint (core/StateIO.hpp).
  template <class W> friend void write(W& w, const BondLengths& l) {
    w.put(l.table_, l.index_, l.plain_);
  }
  template <class R> friend void read(R& r, BondLengths& l) {
    r.get(l.table_, l.index_, l.plain_);
    l.indexTable();
  }

private:
  void indexTable();                 // lookup_ from table_
  std::vector<double> table_;        // distinct lengths, in order of first use
  std::vector<std::uint16_t> index_; // per bond, into table_
  std::vector<double> plain_;        // per bond, once table_ would overflow the index
  std::unordered_map<std::uint64_t, std::uint16_t> lookup_; // bits of a length -> its entry
};

} // namespace spall
