#include "Integrator.H"

#include "error/error.H"

namespace sphFoam
{
std::unique_ptr<Integrator> Integrator::New(const std::string& name, int verletEulerInterval)
{
    if (name == "tvdRK3") return std::make_unique<TvdRK3Integrator>();
    if (name == "symplectic") return std::make_unique<SymplecticIntegrator>();
    if (name == "verlet") return std::make_unique<VerletIntegrator>(verletEulerInterval);
    throw FatalError("unknown integrator '" + name + "': valid are tvdRK3, symplectic, verlet");
}

StepLimits TvdRK3Integrator::advance(Backend& b, const ChooseDt& chooseDt, bool readLimits)
{
    b.update(UpdateStep::save());
    StepLimits limits = firstEvaluation(b, readLimits);
    const double dt = chooseDt(limits);
    b.update(UpdateStep::rk3Stage(1.0, dt));
    b.evaluateRates();
    b.update(UpdateStep::rk3Stage(0.25, dt));
    b.evaluateRates();
    b.update(UpdateStep::rk3Stage(2.0 / 3.0, dt));
    return limits;
}

StepLimits SymplecticIntegrator::advance(Backend& b, const ChooseDt& chooseDt, bool readLimits)
{
    b.update(UpdateStep::save());
    StepLimits limits = firstEvaluation(b, readLimits);
    const double dt = chooseDt(limits);
    b.update(UpdateStep::symplecticPredict(dt));
    b.evaluateRates();
    b.update(UpdateStep::symplecticCorrect(dt));
    return limits;
}

StepLimits VerletIntegrator::advance(Backend& b, const ChooseDt& chooseDt, bool readLimits)
{
    StepLimits limits = firstEvaluation(b, readLimits);
    const double dt = chooseDt(limits);
    // Without a previous state (a run's first step, or a restart from a time
    // folder without Uprev/rhoPrev) an Euler step starts the sequence.
    const bool euler = !previous_ || (steps_ % eulerInterval_) == 0;
    b.update(UpdateStep::verlet(dt, euler));
    ++steps_;
    previous_ = true;
    return limits;
}
} // namespace sphFoam
