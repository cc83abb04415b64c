// Result's lookups and printing.
#include "compare/result.h"

namespace shadecheck::compare {

const ErrorStats& ClassBreakdown::of(PixelClass c) const {
    switch (c) {
    case PixelClass::interior: return interior;
    case PixelClass::edge: return edge;
    case PixelClass::coverage: return coverage;
    case PixelClass::background: return background;
    case PixelClass::seam: return seam;
    }
    return interior;
}

std::vector<std::pair<std::string_view, const DetectorResult*>> regionKinds(const Result& result) {
    if (const auto& a = result.artifacts) {
        return {{"missed_highlight", &a->missedHighlight},
                {"smeared_highlight", &a->smearedHighlight},
                {"faceting", &a->faceting},
                {"missed_light_pool", &a->missedLightPool},
                {"smeared_light_pool", &a->smearedLightPool}};
    }
    if (const auto& e = result.effectChanges) return {{"shadow", &e->shadow}, {"reflection", &e->reflection}};
    return {};
}

std::ostream& operator<<(std::ostream& out, const Result& r) {
    out << "Result{" << r.width << 'x' << r.height << " [";
    for (std::size_t i = 0; i < r.channels.size(); ++i) out << (i ? " " : "") << r.channels[i];
    out << "] " << toString(r.verdict) << ": " << r.overall;
    if (r.classes) out << " interior " << r.classes->interior;
    if (r.artifacts) {
        out << " missed " << r.artifacts->missedHighlight.count() << " smeared "
            << r.artifacts->smearedHighlight.count() << " faceting "
            << r.artifacts->faceting.count();
    }
    for (const Reason& reason : r.reasons) out << "; " << reason.text;
    return out << '}';
}

}  // namespace shadecheck::compare
