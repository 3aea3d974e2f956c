// A back end around another (local_) that forwards what it does not change:
// the base of ParallelBackend (halo exchange, migration) and
// OpenBoundaryBackend (inlet and outlet), which override what they add. It
// keeps the last step's dt, which both need for their displacement bounds.
#pragma once

#include "Backend.H"

#include <memory>
#include <string>

namespace sphFoam
{
class BackendDecorator : public Backend
{
public:
    std::string name() const override { return local_->name(); }
    StepLimits evaluate() override { return local_->evaluate(); }
    void evaluateRates() override { local_->evaluateRates(); }
    unsigned long long takeUnreportedPairs() override { return local_->takeUnreportedPairs(); }
    void update(const UpdateStep& step) override
    {
        if (step.advances()) lastDt_ = step.dt;
        local_->update(step);
    }
    void scaleVelocity(double factor) override { local_->scaleVelocity(factor); }
    void reorder() override { local_->reorder(); }
    void download(ParticleSet& fluid) override { local_->download(fluid); }
    void upload(const ParticleSet& fluid) override { local_->upload(fluid); }
    bool replaceFluid(const ParticleSet& fluid) override { return local_->replaceFluid(fluid); }
    void beginStep() override { local_->beginStep(); }
    void written() override { local_->written(); }
    std::size_t countOutside() const override { return local_->countOutside(); }
    bool threadCountFree() const override { return local_->threadCountFree(); }
    std::string pairLoop() const override { return local_->pairLoop(); }
    //- Both decorators use the step's limits (see Backend).
    bool needsStepLimits() const override { return true; }

protected:
    std::unique_ptr<Backend> local_;
    double lastDt_ = 0;   //!< of the last step (0 before the first)
};
} // namespace sphFoam
