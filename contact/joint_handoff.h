// Contacts at the joints of a fiber: shared descriptions and the hand-off of the spring.
//
// Two consecutive elements k, k+1 of a fiber share the joint sphere. A body touching a
// fiber near a joint therefore overlaps both capsules, with the same geometry when both
// closest axis points sit at the joint of an undeformed straight fiber. Counting both
// would double the force; counting neither would drop it. Each contact is counted with a
// share in [0, 1] (joint_share below, per joint of either element whose neighbour touches
// the same partner; the factors multiply): a contact point on its element's own side of
// the joint plane counts fully, one past the plane (where the neighbour describes the same
// surface) not at all, and within a blend width set by the joint's gap and bend the two
// share it. The share is continuous in the configuration, so the counted force never
// jumps. (It replaced a discrete rule, "interior wins, both at the joint: the lower
// element", which switched between the two descriptions of a deformed joint, whose
// overlaps differ by the bond's joint gap, up to 0.1 r under packing loads: a contact
// switched on at finite overlap gains its elastic energy each time, and in settled
// packings such a switch became a limit cycle that kept them from coming to rest.) On the
// concave side of a bent joint the two contact points lie on their own sides and both
// count; as the bend goes to zero they meet at the plane and share.
// A contact that starts counting this step (no history) on element k±1 while the contact
// of the same partner on k was counted last step and is not now *inherits* k's spring, so
// friction does not reset at every joint.
//
// The slot table is built once per neighbor-list rebuild; per step the rules read only
// flat arrays, in a fixed order.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "core/element_store.h"
#include "core/neighbor_list.h"

namespace fiberdem {

inline constexpr std::uint32_t kNoSlot = 0xffffffffu;

/// For each pair slot (i, j): the slots of (i-1, j), (i+1, j), (i, j-1), (i, j+1) when the
/// shifted element is bonded to the original one (same fiber, consecutive) and the pair is
/// in the list; kNoSlot otherwise. Order: {i lower, i upper, j lower, j upper}.
std::vector<std::array<std::uint32_t, 4>> joint_neighbor_slots(const ElementStore& store,
                                                               const NeighborList& list);

/// Whether parameter s in [-1, 1] of element e sits at the joint with its lower (dir = -1)
/// or upper (dir = +1) bonded neighbour.
inline bool at_joint(const ElementStore& s, std::size_t e, double param, int dir) {
  constexpr double kClamped = 1.0 - 1e-9;  // clamped parameters are exactly +-1; allow round-off
  if (dir > 0) return param >= kClamped && e + 1 < s.size() && s.fiber[e + 1] == s.fiber[e];
  return param <= -kClamped && e > 0 && s.fiber[e - 1] == s.fiber[e];
}

/// The factor by which the contact of element e with a partner is counted because the
/// element f = e + dir across a joint touches the same partner too. e's contact has
/// overlap `overlap`, contact point `point` and chord length `chord`; f's the same with
/// `neighbour_`. A continuous partition of the joint region between the two descriptions:
///   share = 1 - (1 - S(u)) T(q) (1 - D),
///  - u: the signed distance of the middle of the two contact points from the joint plane
///    (through the middle of the two joint axis points, normal to the bisector of the
///    axes), positive on e's side, over the blend width w = |gap| + r |a_e x a_f| (the
///    bond's joint gap plus what the bend adds). S(u) = 0 .. 1 is a smooth step over
///    |u| <= 1 with S(u) + S(-u) = 1, so e and f split the contact (1/2 each on the plane).
///    Taking the same point for both keeps the split exact where each chord, cut by its
///    own element's end, leans into its own element (docs/validation.md, defect 2).
///  - q = neighbour_overlap/overlap, T(q) a smooth ramp from 0 (q = 0) to 1 (q >= 1): a
///    neighbour that only starts to touch takes nothing from e at first.
///  - D: two distinct patches, both counted fully, as on the concave side of a bent joint
///    or along a fiber lying parallel across the joint: the product of a rise from 0 to 1
///    as the contact points move apart from 1/4 to 3/4 of the mean chord, and for each
///    point a rise from 0 to 1 as it lies r/4 to r/2 inside its own element's side of the
///    joint plane. A point on the other side is a cap buried in the union of the two
///    capsules (a phantom of the neighbour's contact) and never counts as distinct.
/// Every factor is continuous in the configuration, so the counted force never jumps. The
/// discrete rule it replaced switched between the two descriptions of a deformed joint,
/// whose overlaps differ by the joint gap (up to 0.1 r under packing loads): a contact
/// switched on at finite overlap each cycle of a limit cycle that kept settled packings
/// from coming to rest (docs/triaxial.md). On an undeformed straight joint w = 0 and the
/// factor is 1 or 0 as the discrete rule gave: it switches where the two descriptions are
/// mirror images.
inline double joint_share(const ElementStore& s, std::size_t e, int dir, const Vec3& point,
                          double overlap, double chord, const Vec3& neighbour_point,
                          double neighbour_overlap, double neighbour_chord) {
  auto smooth = [](double x) {  // 0 for x <= 0, 1 for x >= 1, C1 in between
    const double c = std::clamp(x, 0.0, 1.0);
    return c * c * (3.0 - 2.0 * c);
  };
  const std::size_t f = dir > 0 ? e + 1 : e - 1;
  const std::size_t lower = dir > 0 ? e : f, upper = dir > 0 ? f : e;
  const Vec3 a_lower = body_axis(s.orientation[lower]), a_upper = body_axis(s.orientation[upper]);
  const Vec3 end_lower = s.position[lower] + s.half_length[lower] * a_lower;
  const Vec3 end_upper = s.position[upper] - s.half_length[upper] * a_upper;
  const Vec3 bisector = a_lower + a_upper;
  const double bn = bisector.norm();
  const Vec3 n = bn > 1e-12 ? Vec3(bisector / bn) : a_lower;  // lower -> upper
  const double width = (end_upper - end_lower).norm() + s.radius[e] * a_lower.cross(a_upper).norm();
  // Signed distances from the joint plane, positive on e's side.
  const Vec3 centre = 0.5 * (end_lower + end_upper);
  auto on_e_side = [&](const Vec3& x) { return -static_cast<double>(dir) * (x - centre).dot(n); };
  const double inset = 0.25 * s.radius[e];
  const double mean_chord = 0.5 * (chord + neighbour_chord);
  const double apart = (point - neighbour_point).norm();
  const double distinct = (mean_chord > 0.0 ? smooth((apart / mean_chord - 0.25) / 0.5) : 1.0) *
                          smooth(on_e_side(point) / inset - 1.0) *
                          smooth(-on_e_side(neighbour_point) / inset - 1.0);
  if (distinct >= 1.0) return 1.0;
  const double side = on_e_side(0.5 * (point + neighbour_point));
  double own;  // S(u)
  if (side >= width)
    own = 1.0;
  else if (side <= -width)
    own = 0.0;
  else {
    const double u = side / width;  // |u| < 1 here, so width > 0
    own = 0.5 + 0.25 * u * (3.0 - u * u);
  }
  if (own >= 1.0) return 1.0;
  const double ramp = overlap > 0.0 ? smooth(neighbour_overlap / overlap) : 1.0;  // T(q)
  return 1.0 - (1.0 - own) * ramp * (1.0 - distinct);
}

}  // namespace fiberdem
