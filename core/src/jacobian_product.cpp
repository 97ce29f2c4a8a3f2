#include <odeval/core/jacobian_product.hpp>

namespace odeval {

namespace {

class ProductSink final : public JacobianSink {
 public:
  ProductSink(const VectorX& inverse_mass, ConstPoints dx, ConstPoints dv, Points da)
      : inverse_mass_(inverse_mass), dx_(dx), dv_(dv), da_(da) {}
  void add_position_block(Index row, Index col, const Mat3& dfdx) override {
    if (inverse_mass_[row] != 0) da_.col(row) += inverse_mass_[row] * (dfdx * dx_.col(col));
  }
  void add_velocity_block(Index row, Index col, const Mat3& dfdv) override {
    if (inverse_mass_[row] != 0) da_.col(row) += inverse_mass_[row] * (dfdv * dv_.col(col));
  }

 private:
  const VectorX& inverse_mass_;
  ConstPoints dx_;
  ConstPoints dv_;
  Points da_;
};

}  // namespace

void acceleration_jacobian_product(const ParticleSystem& system, Real t, const State& s, ConstPoints dx, ConstPoints dv,
                                   Points da) {
  da.setZero();
  ProductSink sink(system.inverse_masses(), dx, dv, da);
  system.add_jacobian(t, s, sink);
}

}  // namespace odeval
