#include "model/data/Observables.h"

namespace coalesce::model {

Observables::Observables(std::size_t threshold, std::vector<FrameObservables> frames,
                         NucleationRate rate, CriticalSize criticalSize, MfptRate mfpt)
    : threshold_(threshold), frames_(std::move(frames)), rate_(std::move(rate)),
      criticalSize_(std::move(criticalSize)), mfpt_(std::move(mfpt)) {}

} // namespace coalesce::model
