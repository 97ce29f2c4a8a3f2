/* odeval's plugin ABI: an integrator in a shared library, gated and studied by
 * an unmodified odeval binary (`odeval gate --plugin libmystep.so`).
 *
 * Pure C99, usable from C and C++; no odeval C++ type crosses it. A plugin
 * exports one function,
 *
 *     const odeval_plugin_v1* odeval_plugin(void);
 *
 * returning a pointer to a description that lives as long as the library is
 * loaded (a `static const` struct). odeval reads its first two fields,
 * `abi_version` and `struct_size`, before anything else: they keep their
 * place in every version, so odeval refuses a plugin built for another
 * version with a message instead of reading a struct of another shape.
 *
 * The state layout is odeval's State: N particles, positions x then
 * velocities v, each 3N contiguous doubles, particle i's components at
 * 3 i, 3 i + 1, 3 i + 2.
 *
 * Threads: several runs may be in flight at once, on different threads, each
 * with its own plugin state (create/destroy). The ABI has no global state:
 * a step must touch nothing but its own state, its arguments and what the
 * callbacks give it. */
#ifndef ODEVAL_PLUGIN_H
#define ODEVAL_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The version this header describes. */
#define ODEVAL_PLUGIN_ABI_VERSION 1u

/* The name of the one symbol a plugin exports. */
#define ODEVAL_PLUGIN_SYMBOL "odeval_plugin"

/* Marks the exported function visible when the plugin is compiled with
 * -fvisibility=hidden (and exported on Windows). */
#if defined(_WIN32)
#define ODEVAL_PLUGIN_EXPORT __declspec(dllexport)
#else
#define ODEVAL_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

/* What the integrator may ask of the system during a step, for the run that
 * called it. Every pointer is valid for the duration of one step() call. */
typedef struct odeval_force_callbacks {
  /* Opaque: pass it back as the first argument of the callbacks. */
  void* ctx;
  /* a_out = M^-1 f(t, x, v) for every particle (3N doubles; zero on a pinned
   * particle, whose inverse mass is 0). Each call counts as one force
   * evaluation in odeval's tables. Returns 0, or non-zero when the force could
   * not be evaluated: the step should then return non-zero itself. */
  int (*accelerations)(void* ctx, double t, const double* x, const double* v, double* a_out);
  /* The action of the force Jacobian at (t, x, v) on a vector (dx, dv), for
   * implicit plugins: da_out = K dx + D dv with K = M^-1 df/dx and
   * D = M^-1 df/dv (3N doubles each; zero rows on pinned particles).
   * Matrix-free: nothing of size N^2 is formed. Counts as one Jacobian
   * evaluation. Returns 0, or non-zero on failure (as accelerations). */
  int (*jacobian_apply)(void* ctx, double t, const double* x, const double* v, const double* dx, const double* dv,
                        double* da_out);
  /* The N particle masses (a pinned particle keeps its mass here; its
   * acceleration is zero all the same). */
  const double* masses;
  /* The N inverse masses: 0 on a pinned particle. */
  const double* inverse_masses;
  /* Non-zero when some force depends on v (damping, drag): the acceleration
   * at the end of one step, evaluated with a provisional velocity, is then
   * not the next step's starting one, and must not be reused as it. */
  int velocity_dependent;
} odeval_force_callbacks;

/* What a plugin describes (version 1). Fields marked optional may be 0/NULL. */
typedef struct odeval_plugin_v1 {
  /* ODEVAL_PLUGIN_ABI_VERSION as the plugin was built. */
  uint32_t abi_version;
  /* sizeof(odeval_plugin_v1) as the plugin was built. */
  uint32_t struct_size;
  /* The integrator's name in tables and gates files: non-empty, and unlike
   * every built-in integrator's name. */
  const char* name;
  /* The order of the global error the scheme claims on position-only forces
   * (>= 1). */
  int order;
  /* Optional: its order with velocity-dependent forces (damping, drag) as
   * implemented; 0 means the same as `order`. */
  int order_velocity_dependent;
  /* Optional: non-zero when the scheme claims to be symplectic on
   * position-only forces. */
  int symplectic;
  /* Optional: makes the per-run state (scratch buffers) for n_particles
   * particles, or returns NULL when it cannot (the run then fails with a
   * message). NULL: the plugin keeps no state and step() receives NULL. Called
   * before a run's first step, and again (after destroy) when the particle
   * count changes or when odeval restarts from a state the previous step did
   * not produce: a state may carry the last force evaluation from one step to
   * the next. */
  void* (*create)(size_t n_particles);
  /* Optional: frees what create() made. Called once per created state. */
  void (*destroy)(void* state);
  /* Required: advances (x, v) from time t to t + h in place. Returns 0, or
   * non-zero when the step could not be taken (a solver did not converge):
   * the run then stops with a failure naming the time and `message`, which
   * the step may fill (message_size bytes, including the terminating NUL;
   * it holds an empty string on entry). A step that produces non-finite
   * values need not say so: odeval checks every state and reports a
   * divergence. */
  int (*step)(void* state, size_t n_particles, double* x, double* v, double t, double h,
              const odeval_force_callbacks* f, char* message, size_t message_size);
} odeval_plugin_v1;

/* The type of the exported function. */
typedef const odeval_plugin_v1* (*odeval_plugin_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* ODEVAL_PLUGIN_H */
