// Format 1.1's derived arrays (Documentation/HDF5Schema.md): a take read from BVH stores its
// raw channels (field data `BVH:Motion`, with `BVH:Offsets`, `BVH:Channels`, `BVH:EndSite`,
// `JointNames`, `JointParents`), and its points and `Orientation` are what the BVH reader's
// forward kinematics (mocap::bvh::ForwardKinematics, the one implementation) makes of them.
// The writer stores such arrays only as placeholders when recomputing them gives the same
// bits; the reader recomputes them. Private to the module.
#ifndef MocapHDF5Kinematics_h
#define MocapHDF5Kinematics_h

#include "MocapBVHKinematics.h"

#include <string>

class vtkPolyData;

namespace mocap
{
namespace hdf5
{
/**
 * Whether `take`'s points and point-data `Orientation` are, bit for bit, the forward
 * kinematics of its BVH field data with the length scale the BVH reader used (from the
 * `BVH:FileUnits` and `Units` field data; 1 when they agree). `scale` receives that factor.
 * Checked in blocks of frames, so it needs little memory beyond the take.
 */
bool IsBVHForwardKinematics(vtkPolyData* take, bvh::SinCos sinCos, int threads, double& scale);

/**
 * Fill `take`'s points (3 components) and point-data `Orientation` (4 components), both
 * already allocated to frames x joints tuples, by forward kinematics of its BVH field data.
 * Every field-data array it uses is checked first (a damaged file gives a message naming the
 * array, never a crash).
 */
bool ComputeBVHForwardKinematics(
  vtkPolyData* take, double scale, bvh::SinCos sinCos, int threads, std::string& error);
} // namespace hdf5
} // namespace mocap

#endif
