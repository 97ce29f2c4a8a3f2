#pragma once
// The scalar types and Eigen shapes of the core.
//
// The core is written once for any scalar S (BasicState<S>, BasicForce<S>,
// BasicParticleSystem<S>, ...) and compiled for float (what games run),
// double (`Real`, every study's working precision) and long double (the
// extended-precision references): see scalar_cast.hpp for how a system built
// in double is evaluated in another precision. The unprefixed names (State,
// Force, ParticleSystem, Vec3, ...) are the double ones.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace odeval {

using Real = double;
using Index = Eigen::Index;

// The Eigen shapes of scalar S.
template <class S>
struct Shapes {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  using VectorX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  using Matrix3X = Eigen::Matrix<S, 3, Eigen::Dynamic>;
  // Views of 3 x N blocks inside a contiguous buffer (one column per particle).
  using PointsMap = Eigen::Map<Matrix3X>;
  using ConstPointsMap = Eigen::Map<const Matrix3X>;
  // Parameter types: bind to a Matrix3X or a map of one without copying.
  using Points = Eigen::Ref<Matrix3X>;
  using ConstPoints = Eigen::Ref<const Matrix3X>;
};

using Vec3 = Shapes<Real>::Vec3;
using Mat3 = Shapes<Real>::Mat3;
using VectorX = Shapes<Real>::VectorX;
using Matrix3X = Shapes<Real>::Matrix3X;
using PointsMap = Shapes<Real>::PointsMap;
using ConstPointsMap = Shapes<Real>::ConstPointsMap;
using Points = Shapes<Real>::Points;
using ConstPoints = Shapes<Real>::ConstPoints;

}  // namespace odeval
