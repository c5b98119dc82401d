#pragma once
// Binary state of engines and the scene for checkpoints (docs/checkpoint.md). Values are stored
// in the machine's byte order, which must be little-endian (checked at compile time), so a
// checkpoint moves between little-endian machines. StateWriter::put(a, b, ...) and
// StateReader::get(a, b, ...) take the same list; SPALL_ENGINE_STATE(members...) defines an
// engine's saveState/restoreState from one list, so the two cannot drift apart.
#include "core/Types.hpp"
#include <array>
#include <bit>
#include <cstring>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace spall {

static_assert(std::endian::native == std::endian::little, "checkpoints are little-endian");
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are stored as packed doubles");

template <class T>
concept RawValue = std::is_arithmetic_v<T> || std::is_enum_v<T>;

class StateWriter {
public:
  template <class... T> void put(const T&... v) { (write(*this, v), ...); }
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  const std::string& bytes() const { return bytes_; }

private:
  std::string bytes_;
};

class StateReader {
public:
  // `what` names the data in errors ("checkpoint X, engine Y").
  StateReader(const char* data, std::size_t size, std::string what)
      : p_(data), end_(data + size), what_(std::move(what)) {}
  template <class... T> void get(T&... v) { (read(*this, v), ...); }
  void raw(void* p, std::size_t n);
  bool atEnd() const { return p_ == end_; }
  std::size_t left() const { return static_cast<std::size_t>(end_ - p_); }
  [[noreturn]] void fail(const std::string& why) const; // ConfigError naming `what`

private:
  const char* p_;
  const char* end_;
  std::string what_;
};

template <RawValue T> void write(StateWriter& w, const T& v) {
  w.raw(&v, sizeof v);
}
template <RawValue T> void read(StateReader& r, T& v) {
  r.raw(&v, sizeof v);
}

inline void write(StateWriter& w, const Vec3& v) {
  w.raw(v.data(), sizeof(double) * 3);
}
inline void read(StateReader& r, Vec3& v) {
  r.raw(v.data(), sizeof(double) * 3);
}

inline void write(StateWriter& w, const std::string& s) {
  write(w, static_cast<std::uint64_t>(s.size()));
  w.raw(s.data(), s.size());
}
void read(StateReader& r, std::string& s);

template <class T> void write(StateWriter& w, const std::vector<T>& v) {
  write(w, static_cast<std::uint64_t>(v.size()));
  if constexpr (RawValue<T> || std::is_same_v<T, Vec3>)
    w.raw(v.data(), sizeof(T) * v.size());
  else
    for (const auto& e : v) write(w, e);
}
template <class T> void read(StateReader& r, std::vector<T>& v) {
  std::uint64_t n = 0;
  read(r, n);
  if (n > r.left()) r.fail("a list is longer than the data"); // every element has >= 1 byte
  v.resize(n);
  if constexpr (RawValue<T> || std::is_same_v<T, Vec3>)
    r.raw(v.data(), sizeof(T) * v.size());
  else
    for (auto& e : v) read(r, e);
}

template <class T> void write(StateWriter& w, const std::optional<T>& o) {
  write(w, static_cast<std::uint8_t>(o.has_value()));
  if (o) write(w, *o);
}
template <class T> void read(StateReader& r, std::optional<T>& o) {
  std::uint8_t has = 0;
  read(r, has);
  o.reset();
  if (has) read(r, o.emplace());
}

template <RawValue T, std::size_t N> void write(StateWriter& w, const std::array<T, N>& a) {
  w.raw(a.data(), sizeof(T) * N);
}
template <RawValue T, std::size_t N> void read(StateReader& r, std::array<T, N>& a) {
  r.raw(a.data(), sizeof(T) * N);
}

template <class A, class B> void write(StateWriter& w, const std::pair<A, B>& p) {
  w.put(p.first, p.second);
}
template <class A, class B> void read(StateReader& r, std::pair<A, B>& p) {
  r.get(p.first, p.second);
}

} // namespace spall

// Inside an engine class: saveState/restoreState of the listed members (all mutable state).
#define SPALL_ENGINE_STATE(...)                                                                    \
  void saveState(::spall::StateWriter& w) const override {                                         \
    w.put(__VA_ARGS__);                                                                            \
  }                                                                                                \
  void restoreState(::spall::StateReader& r) override {                                            \
    r.get(__VA_ARGS__);                                                                            \
  }
