#pragma once
/// @file
/// Build-time pairing of a mirror-symmetric cloth's constraints with their mirror images
/// (xpbd_cloth.hpp), so that both are solved with the same arithmetic on mirrored positions.

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "toorad/core/check.hpp"

namespace toorad {
namespace detail {

/// The mirror image of every constraint: partner[j] is the constraint on the images of sets[j]'s
/// first two particles (the key: sets are sorted by it, lowest first). Empty without a mirror.
/// @throws InvalidArgument if an image is not among the sets or shares a free particle with the
///         original (`what` names the kind of constraint).
template <std::size_t K>
std::vector<std::size_t> mirror_partners(const std::vector<std::array<int, K>>& sets, const std::vector<int>& mirror,
                                         const std::vector<bool>& gripped, const char* what) {
  std::vector<std::size_t> partner;
  if (mirror.empty()) return partner;
  auto key_less = [](const std::array<int, K>& l, const std::array<int, K>& r) {
    return l[0] != r[0] ? l[0] < r[0] : l[1] < r[1];
  };
  for (const auto& set : sets) {
    const int a = mirror[static_cast<std::size_t>(set[0])], b = mirror[static_cast<std::size_t>(set[1])];
    std::array<int, K> key{};
    key[0] = std::min(a, b);
    key[1] = std::max(a, b);
    const auto found = std::lower_bound(sets.begin(), sets.end(), key, key_less);
    TOORAD_CHECK(found != sets.end() && (*found)[0] == key[0] && (*found)[1] == key[1], "ClothMesh.mirror: the ", what,
                 " of edge (", set[0], ", ", set[1], ") maps to edge (", key[0], ", ", key[1],
                 "), which has none: the mesh is not mirror-symmetric");
    const std::size_t image = static_cast<std::size_t>(found - sets.begin());
    partner.push_back(image);
    if (image == partner.size() - 1) continue;  // its own image
    for (int p : set) {
      const bool shared = std::find(found->begin(), found->end(), p) != found->end();
      TOORAD_CHECK(!shared || gripped[static_cast<std::size_t>(p)], "ClothMesh.mirror: the ", what, " of edge (",
                   set[0], ", ", set[1], ") and its image share the free particle ", p,
                   ": they cannot be solved in one colour");
    }
  }
  return partner;
}

}  // namespace detail
}  // namespace toorad
