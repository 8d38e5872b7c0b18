// Where a point given on a plate (x, y) lies in the plate's mesh, as the bilinear shape functions of the element
// that contains it: N_i(xi, eta) = (1 + xi_i xi)(1 + eta_i eta)/4 of the MITC4 element (Bathe, Finite Element
// Procedures, 1996, Sec. 5.3), with (xi, eta) from the inverse isoparametric map of the element's horizontal
// projection (Newton on x(xi, eta) = sum N_i x_i). A point load F at the point becomes the consistent nodal
// loads N_i F (the work-equivalent loads of the element's displacement field, Zienkiewicz & Taylor, The Finite
// Element Method, Vol. 1, 2000, Sec. 2.4), and a probe reads sum N_i u_i. With snapping requested (or for a
// point outside every element, within the largest element diagonal, e.g. just outside a chord of an arc edge),
// the point used is the nearest node, or the nearest point of the nearest element, and its distance from the
// requested point is reported.
#pragma once
#include <vector>

#include "bodies/structure_model.h"

namespace rtb::bodies {

struct PlatePointInterpolation {
  std::vector<int> nodes;       // model nodes (four element corners, or one node when snapped)
  std::vector<double> weights;  // shape-function values at the point used (sum 1)
  double snap_distance = 0;     // horizontal distance from the requested point to the point used [m]
  bool snapped = false;         // the nearest node was used (on request)
};

// The point `p` of its plate: interpolated in the containing element, or the nearest node when `snap`.
// Throws ConfigError (prefixed with `who`) when the point lies off the plate (farther from every element than
// the largest element diagonal).
PlatePointInterpolation interpolate_plate_point(const StructureModel& model, const PlatePoint& p, bool snap,
                                                const std::string& who);

}  // namespace rtb::bodies
