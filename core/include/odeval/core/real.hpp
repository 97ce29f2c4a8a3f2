#pragma once
// The one place where odeval's scalar type and its Eigen shapes are chosen.
// A single-precision build of the integrators (what games run) changes `Real`
// here and nothing else.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace odeval {

using Real = double;
using Index = Eigen::Index;

using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Mat3 = Eigen::Matrix<Real, 3, 3>;
using VectorX = Eigen::Matrix<Real, Eigen::Dynamic, 1>;
using Matrix3X = Eigen::Matrix<Real, 3, Eigen::Dynamic>;

// Views of 3 x N blocks inside a contiguous buffer (one column per particle).
using PointsMap = Eigen::Map<Matrix3X>;
using ConstPointsMap = Eigen::Map<const Matrix3X>;
// Parameter types: bind to a Matrix3X or a map of one without copying.
using Points = Eigen::Ref<Matrix3X>;
using ConstPoints = Eigen::Ref<const Matrix3X>;

}  // namespace odeval
