#pragma once
/// @file
/// Build-time graph colouring of a cloth's constraints (xpbd_cloth.hpp): no two constraints of one
/// colour share a free particle, so a colour's constraints can be solved one after another without
/// a store-to-load dependency, and a constraint and its mirror image share a colour.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <numeric>
#include <utility>
#include <vector>

namespace toorad {
namespace detail {

/// Greedy colouring of constraints (each a set of K particles; gripped particles do not conflict
/// since they never move): in index order, constraint j and its partner (its mirror image,
/// partner[j]; partner empty = each its own) get the smallest colour not used by any constraint
/// sharing a free particle with either. Returns the colour per constraint and the number of
/// colours. A constraint and its partner must share no free particle (the model checks).
template <std::size_t K>
std::pair<std::vector<int>, int> greedy_colours(const std::vector<std::array<int, K>>& sets, int particles,
                                                const std::vector<bool>& gripped,
                                                const std::vector<std::size_t>& partner) {
  std::vector<int> colour(sets.size(), -1);
  std::size_t words = 1;
  std::vector<std::uint64_t> used(static_cast<std::size_t>(particles) * words, 0);
  int colours = 0;
  for (std::size_t j = 0; j < sets.size(); ++j) {
    if (colour[j] >= 0) continue;  // coloured with its partner
    const std::array<std::size_t, 2> group = {j, partner.empty() ? j : partner[j]};
    int chosen = -1;
    while (chosen < 0) {
      for (std::size_t w = 0; w < words && chosen < 0; ++w) {
        std::uint64_t taken = 0;
        for (std::size_t member : group) {
          for (int p : sets[member]) {
            if (!gripped[static_cast<std::size_t>(p)]) taken |= used[static_cast<std::size_t>(p) * words + w];
          }
        }
        if (~taken != 0) {
          int bit = 0;
          while ((taken >> bit) & 1U) ++bit;
          chosen = static_cast<int>(w) * 64 + bit;
        }
      }
      if (chosen < 0) {  // every colour so far is taken: widen the masks
        std::vector<std::uint64_t> wider(static_cast<std::size_t>(particles) * words * 2, 0);
        for (std::size_t p = 0; p < static_cast<std::size_t>(particles); ++p) {
          std::copy_n(used.begin() + static_cast<std::ptrdiff_t>(p * words), words,
                      wider.begin() + static_cast<std::ptrdiff_t>(p * words * 2));
        }
        used.swap(wider);
        words *= 2;
      }
    }
    colours = std::max(colours, chosen + 1);
    const auto word = static_cast<std::size_t>(chosen / 64);
    const std::uint64_t bit = std::uint64_t(1) << (chosen % 64);
    for (std::size_t member : group) {
      colour[member] = chosen;
      for (int p : sets[member]) used[static_cast<std::size_t>(p) * words + word] |= bit;
    }
  }
  return {std::move(colour), colours};
}

/// Constraint order: all-free constraints first, then those touching a gripped particle; by colour
/// within each group; by index within a colour.
template <std::size_t K>
std::vector<std::size_t> colour_order(const std::vector<std::array<int, K>>& sets, const std::vector<int>& colour,
                                      const std::vector<bool>& gripped, std::size_t& free_count) {
  std::vector<char> anchored(sets.size(), 0);
  for (std::size_t j = 0; j < sets.size(); ++j) {
    for (int p : sets[j]) anchored[j] = static_cast<char>(anchored[j] | (gripped[static_cast<std::size_t>(p)] ? 1 : 0));
  }
  std::vector<std::size_t> order(sets.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t l, std::size_t r) {
    if (anchored[l] != anchored[r]) return anchored[l] < anchored[r];
    return colour[l] < colour[r];
  });
  free_count = static_cast<std::size_t>(std::count(anchored.begin(), anchored.end(), 0));
  return order;
}

}  // namespace detail
}  // namespace toorad
