// The Integrator adapter of a plugin: forwards step() to the plugin's step,
// with callbacks that evaluate forces through the base class's counted path.
#include <odeval/plugins/plugin_integrator.hpp>

#include <odeval/core/jacobian_product.hpp>

#include "plugin_library.hpp"

#include <array>
#include <exception>
#include <sstream>

namespace odeval::plugins {

using execution::IntegratorChoice;

namespace {

using detail::PluginLibrary;

class PluginIntegrator final : public Integrator {
 public:
  explicit PluginIntegrator(std::shared_ptr<const PluginLibrary> library) : library_(std::move(library)) {}
  ~PluginIntegrator() override { release_state(); }
  PluginIntegrator(const PluginIntegrator&) = delete;
  PluginIntegrator& operator=(const PluginIntegrator&) = delete;

  [[nodiscard]] IntegratorTraits traits() const override {
    const odeval_plugin_v1& p = library_->plugin();
    return {library_->name(), p.order, p.order_velocity_dependent == 0 ? p.order : p.order_velocity_dependent,
            p.symplectic != 0};
  }

  void step(const ParticleSystem& system, State& s, Real t, Real h) override {
    const odeval_plugin_v1& p = library_->plugin();
    const Index n = s.size();
    if (state_particles_ != n) {
      release_state();
      if (p.create) {
        state_ = p.create(static_cast<std::size_t>(n));
        if (!state_) fail(t, h, "create() made no state for " + std::to_string(n) + " particles");
      }
      state_particles_ = n;
    }
    // One context per step: what the callbacks need, and the first exception
    // they caught (it must not cross the plugin's C frames).
    Context context{this, &system, n, nullptr};
    const odeval_force_callbacks callbacks{&context,
                                           &Context::accelerations,
                                           &Context::jacobian_apply,
                                           system.masses().data(),
                                           system.inverse_masses().data(),
                                           system.velocity_dependent() ? 1 : 0};
    std::array<char, 512> message{};
    const int status = p.step(state_, static_cast<std::size_t>(n), s.x().data(), s.v().data(), t, h, &callbacks,
                              message.data(), message.size());
    if (context.error) std::rethrow_exception(context.error);
    if (status != 0) {
      message.back() = '\0';  // a plugin that filled the whole buffer
      std::string why = "status " + std::to_string(status);
      if (message.front() != '\0') why += ": " + std::string(message.data());
      fail(t, h, why);
    }
  }

  // A state the previous step did not produce: the plugin's state may carry
  // something from it, so the next step starts from a fresh one.
  void reset() override { release_state(); }

 private:
  struct Context {
    PluginIntegrator* self;
    const ParticleSystem* system;
    Index n;
    std::exception_ptr error;

    static int accelerations(void* ctx, double t, const double* x, const double* v, double* a_out) {
      auto& c = *static_cast<Context*>(ctx);
      return c.guarded([&] {
        c.self->accelerations(*c.system, t, ConstPointsMap(x, 3, c.n), ConstPointsMap(v, 3, c.n),
                              PointsMap(a_out, 3, c.n));
      });
    }
    static int jacobian_apply(void* ctx, double t, const double* x, const double* v, const double* dx, const double* dv,
                              double* da_out) {
      auto& c = *static_cast<Context*>(ctx);
      return c.guarded([&] { c.self->apply_jacobian(*c.system, t, x, v, dx, dv, da_out); });
    }
    // A C callback never lets an exception escape: keep the first, return -1.
    template <class F>
    int guarded(F&& f) {
      try {
        f();
        return 0;
      } catch (...) {
        if (!error) error = std::current_exception();
        return -1;
      }
    }
  };

  void apply_jacobian(const ParticleSystem& system, Real t, const double* x, const double* v, const double* dx,
                      const double* dv, double* da_out) {
    const Index n = system.size();
    // add_jacobian reads a State: copy the point into one kept for the purpose.
    point_.resize(n);
    point_.x() = ConstPointsMap(x, 3, n);
    point_.v() = ConstPointsMap(v, 3, n);
    count_jacobian();
    acceleration_jacobian_product(system, t, point_, ConstPointsMap(dx, 3, n), ConstPointsMap(dv, 3, n),
                                  PointsMap(da_out, 3, n));
  }

  [[noreturn]] void fail(Real t, Real h, const std::string& why) const {
    std::ostringstream text;
    text << library_->name() << ": step from t = " << t << " (h = " << h << ") failed: " << why;
    throw StepFailure(text.str(), t);
  }

  void release_state() {
    if (state_) library_->plugin().destroy(state_);
    state_ = nullptr;
    state_particles_ = -1;
  }

  std::shared_ptr<const PluginLibrary> library_;
  void* state_ = nullptr;
  Index state_particles_ = -1;  // -1: no state made yet
  State point_;                 // where the Jacobian is applied
};

}  // namespace

IntegratorChoice load_plugin_integrator(const std::filesystem::path& library) {
  auto loaded = std::make_shared<const PluginLibrary>(library);
  for (const auto& e : integrator_catalog()) {
    if (e.name == loaded->name()) {
      throw PluginError(loaded->file() + ": plugin '" + loaded->name() + "' has the name of a built-in integrator");
    }
  }
  std::string name = loaded->name();
  return {std::move(name), [loaded] { return std::make_unique<PluginIntegrator>(loaded); }};
}

}  // namespace odeval::plugins
