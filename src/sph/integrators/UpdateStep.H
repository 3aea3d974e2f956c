// One update of the fluid state as a value: which per-particle rule of
// ParticleUpdates.H runs and its coefficients. The integrator drivers
// (solver/Integrator.C) hand these to Backend::update; a back end maps the
// value to its rule once per call (visitRule) and loops that rule over its
// particles (backends/common/BackendUpdates.H), so the per-stage virtual
// functions of each back end and decorator are one.
// Adding an integrator: its rule in ParticleUpdates.H, an entry in
// UpdateRule and its case in visitRule below, its driver in Integrator.C.
#pragma once

#include "ParticleUpdates.H"

namespace sphFoam
{
enum class UpdateRule
{
    save,                //!< y0 <- y (the start of a multi-stage step)
    rk3Stage,            //!< TVD-RK3 stage of weight c
    symplecticPredict,   //!< half step from y0
    symplecticCorrect,   //!< full step from y0 with the half-step rates
    verlet,              //!< Verlet's leapfrog step from the previous state
    verletEuler          //!< Verlet's Euler step (restarts the two sequences)
};

struct UpdateStep
{
    UpdateRule rule = UpdateRule::save;
    double dt = 0;   //!< the step's (every rule but save)
    double c = 1;    //!< the RK3 stage's weight

    static UpdateStep save() { return {UpdateRule::save, 0, 1}; }
    static UpdateStep rk3Stage(double c, double dt) { return {UpdateRule::rk3Stage, dt, c}; }
    static UpdateStep symplecticPredict(double dt) { return {UpdateRule::symplecticPredict, dt, 1}; }
    static UpdateStep symplecticCorrect(double dt) { return {UpdateRule::symplecticCorrect, dt, 1}; }
    static UpdateStep verlet(double dt, bool euler) { return {euler ? UpdateRule::verletEuler : UpdateRule::verlet, dt, 1}; }

    //- Does it move the particles by dt (every rule but save)? The decorators
    //  keep that dt for their displacement bounds.
    bool advances() const { return rule != UpdateRule::save; }
    bool isVerlet() const { return rule == UpdateRule::verlet || rule == UpdateRule::verletEuler; }
};

//- The saving of y0 as a rule (the other rules' signature): y0 <- y.
struct SaveRule
{
    SPH_HD void operator()(dvec& x, rvec& v, real& rho, dvec& x0, rvec& v0, real& rho0, const rvec&, real) const
    {
        x0 = x;
        v0 = v;
        rho0 = rho;
    }
};

//- Calls apply(rule) with the rule struct of ParticleUpdates.H that step
//  names: one switch a call, outside any per-particle loop, so each loop is
//  compiled for one rule (as a loop over Rk3Rule alone was before).
template<class Apply>
void visitRule(const UpdateStep& step, Apply&& apply)
{
    switch (step.rule)
    {
    case UpdateRule::save: apply(SaveRule{}); return;
    case UpdateRule::rk3Stage: apply(Rk3Rule{step.c, step.dt}); return;
    case UpdateRule::symplecticPredict: apply(SymplecticPredictRule{step.dt}); return;
    case UpdateRule::symplecticCorrect: apply(SymplecticCorrectRule{step.dt}); return;
    case UpdateRule::verlet: apply(VerletRule{step.dt, false}); return;
    case UpdateRule::verletEuler: apply(VerletRule{step.dt, true}); return;
    }
}
} // namespace sphFoam
