// ParaView output: an XDMF file beside the HDF5 result that opens its snapshots directly
// as a time series. Each fiber is a polyline through its axis ends and joints
// (/snapshots/<k>/fiber_points) with the fiber radius as a point attribute, so a Tube
// filter (radius by the "radius" array) shows the real fibers; the six box walls are a
// second grid of quadrilaterals from /snapshots/<k>/box.
#pragma once

#include <string>
#include <vector>

namespace fiberdem {

struct XdmfSnapshot {
  int index;      ///< k of /snapshots/<k>
  double time;    ///< s
  double strain;  ///< axial strain
};

/// Writes the XDMF text for `snapshots` of the HDF5 file `h5_name` (referenced by its file
/// name, so the two files can be moved together). points_per_fiber = elements per fiber + 1
/// (every fiber of a triaxial packing has the same count); `radius_path` is a dataset of
/// one radius per polyline point.
void write_xdmf(const std::string& xdmf_path, const std::string& h5_name,
                const std::vector<XdmfSnapshot>& snapshots, std::size_t fibers,
                std::size_t points_per_fiber, const std::string& radius_path);

}  // namespace fiberdem
