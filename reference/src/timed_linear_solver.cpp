#include "timed_linear_solver.hpp"

#include <new>

namespace odeval::detail {

namespace {

struct Content {
  SUNLinearSolver inner;
  LinearSolverTimes* times;
};

Content& content(SUNLinearSolver s) { return *static_cast<Content*>(s->content); }
SUNLinearSolver inner(SUNLinearSolver s) { return content(s).inner; }

SUNLinearSolver_Type gettype(SUNLinearSolver s) { return inner(s)->ops->gettype(inner(s)); }
SUNLinearSolver_ID getid(SUNLinearSolver s) { return inner(s)->ops->getid(inner(s)); }
int setatimes(SUNLinearSolver s, void* data, SUNATimesFn f) { return inner(s)->ops->setatimes(inner(s), data, f); }
int setpreconditioner(SUNLinearSolver s, void* data, SUNPSetupFn setup, SUNPSolveFn solve) {
  return inner(s)->ops->setpreconditioner(inner(s), data, setup, solve);
}
int setscalingvectors(SUNLinearSolver s, N_Vector s1, N_Vector s2) {
  return inner(s)->ops->setscalingvectors(inner(s), s1, s2);
}
int setzeroguess(SUNLinearSolver s, booleantype onoff) { return inner(s)->ops->setzeroguess(inner(s), onoff); }
int initialize(SUNLinearSolver s) { return inner(s)->ops->initialize(inner(s)); }
int setup(SUNLinearSolver s, SUNMatrix a) {
  return content(s).times->setups.run([&] { return inner(s)->ops->setup(inner(s), a); });
}
int solve(SUNLinearSolver s, SUNMatrix a, N_Vector x, N_Vector b, realtype tol) {
  return content(s).times->solves.run([&] { return inner(s)->ops->solve(inner(s), a, x, b, tol); });
}
int numiters(SUNLinearSolver s) { return inner(s)->ops->numiters(inner(s)); }
realtype resnorm(SUNLinearSolver s) { return inner(s)->ops->resnorm(inner(s)); }
sunindextype lastflag(SUNLinearSolver s) { return inner(s)->ops->lastflag(inner(s)); }
int space(SUNLinearSolver s, long* real_words, long* integer_words) {
  return inner(s)->ops->space(inner(s), real_words, integer_words);
}
N_Vector resid(SUNLinearSolver s) { return inner(s)->ops->resid(inner(s)); }
int free_wrapper(SUNLinearSolver s) {
  if (!s) return 0;
  delete static_cast<Content*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return 0;
}

}  // namespace

SUNLinearSolver make_timed_linear_solver(SUNLinearSolver wrapped, LinearSolverTimes* times, SUNContext context) {
  SUNLinearSolver s = SUNLinSolNewEmpty(context);
  if (!s) return nullptr;
  s->content = new (std::nothrow) Content{wrapped, times};
  if (!s->content) {
    SUNLinSolFreeEmpty(s);
    return nullptr;
  }
  // The operations the wrapped solver has, and only those: CVODE reads
  // which are present (an iterative solver's setatimes, a matrix-based
  // one's lack of it).
  const auto& from = *wrapped->ops;
  auto& to = *s->ops;
  to.gettype = from.gettype ? gettype : nullptr;
  to.getid = from.getid ? getid : nullptr;
  to.setatimes = from.setatimes ? setatimes : nullptr;
  to.setpreconditioner = from.setpreconditioner ? setpreconditioner : nullptr;
  to.setscalingvectors = from.setscalingvectors ? setscalingvectors : nullptr;
  to.setzeroguess = from.setzeroguess ? setzeroguess : nullptr;
  to.initialize = from.initialize ? initialize : nullptr;
  to.setup = from.setup ? setup : nullptr;
  to.solve = from.solve ? solve : nullptr;
  to.numiters = from.numiters ? numiters : nullptr;
  to.resnorm = from.resnorm ? resnorm : nullptr;
  to.lastflag = from.lastflag ? lastflag : nullptr;
  to.space = from.space ? space : nullptr;
  to.resid = from.resid ? resid : nullptr;
  to.free = free_wrapper;
  return s;
}

}  // namespace odeval::detail
