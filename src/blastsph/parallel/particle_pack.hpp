#pragma once
/// \file particle_pack.hpp
/// Particles as bytes for the messages of the domain decomposition
/// (docs/parallel.md): every field of Particles::for_each_field, field after
/// field, so a particle crosses ranks with its whole state (the extras of
/// the burn and the RZ hoop rate included) and nothing can be left behind.
/// Every rank builds the same fields in the same order from the same deck,
/// so the layout needs no header.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "blastsph/core/particles.hpp"

namespace blastsph::par {

/// Bytes one particle takes in a message.
template <int D>
std::size_t particle_bytes(Particles<D>& P) {
  std::size_t b = 0;
  P.for_each_field([&](const char*, FieldRole, auto& arr) { b += sizeof(arr[0]); });
  return b;
}

/// Append particles P[idx[0]], P[idx[1]], ... to `buf`.
template <int D>
void pack(Particles<D>& P, const std::vector<uint32_t>& idx, std::vector<char>& buf) {
  const std::size_t start = buf.size();
  buf.resize(start + idx.size() * particle_bytes(P));
  char* out = buf.data() + start;
  P.for_each_field([&](const char*, FieldRole, auto& arr) {
    constexpr std::size_t s = sizeof(arr[0]);
    for (uint32_t i : idx) {
      std::memcpy(out, &arr[i], s);
      out += s;
    }
  });
}

/// Append the `count` particles of a buffer written by pack() to P.
template <int D>
void unpack_append(Particles<D>& P, const char* data, std::size_t count) {
  const std::size_t n0 = P.size();
  P.resize(n0 + count);
  P.for_each_field([&](const char*, FieldRole, auto& arr) {
    const std::size_t s = sizeof(arr[0]) * count;
    if (s) std::memcpy(static_cast<void*>(&arr[n0]), data, s);
    data += s;
  });
}

/// Append the particles of a buffer that holds the pack() blocks of several
/// senders back to back, `bytes[k]` bytes from sender k.
template <int D>
void unpack_blocks(Particles<D>& P, const std::vector<char>& buf, const std::vector<std::size_t>& bytes) {
  const std::size_t b = particle_bytes(P);
  std::size_t off = 0;
  for (std::size_t n : bytes) {
    if (b == 0 || n % b != 0 || off + n > buf.size()) throw std::runtime_error("particle message of a foreign layout");
    unpack_append(P, buf.data() + off, n / b);
    off += n;
  }
}

/// An empty store with the same extra fields (names, order) as `like`.
template <int D>
Particles<D> empty_like(const Particles<D>& like) {
  Particles<D> out;
  for (const auto& [name, arr] : like.extra) out.extra.emplace_back(name, std::vector<double>{});
  return out;
}

/// Reorder P by particle id (a gathered store from several ranks reads in
/// the order a one-rank run would give after its own reordering by id).
template <int D>
void sort_by_id(Particles<D>& P) {
  std::vector<uint32_t> order(P.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&P](uint32_t a, uint32_t b) { return P.id[a] < P.id[b]; });
  P.permute(order);
}

}  // namespace blastsph::par
