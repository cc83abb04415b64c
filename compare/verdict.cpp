// The verdict rules of verdict.h, each with the line that explains it.
#include "compare/verdict.h"

#include "compare/number_format.h"

namespace shadecheck::compare {

namespace {

std::string countText(std::size_t count, double percent) {
    return std::to_string(count) + " pixels (" + formatNumber(percent, 3) + "%)";
}

}  // namespace

std::string_view toString(Verdict verdict) {
    switch (verdict) {
    case Verdict::pass: return "pass";
    case Verdict::warn: return "warn";
    case Verdict::fail: return "fail";
    case Verdict::error: return "error";
    }
    return "?";
}

int exitCode(Verdict verdict) {
    switch (verdict) {
    case Verdict::pass: return 0;
    case Verdict::warn: return 1;
    case Verdict::fail: return 2;
    case Verdict::error: return 4;
    }
    return 2;
}

Verdict worse(Verdict a, Verdict b) {
    return static_cast<int>(a) >= static_cast<int>(b) ? a : b;
}

Decision decide(const ErrorStats& s, const Thresholds& t) {
    std::vector<Reason> failures;
    std::vector<Reason> warnings;
    auto fail = [&failures](std::string text) { failures.push_back({Verdict::fail, std::move(text)}); };
    auto warn = [&warnings](std::string text) { warnings.push_back({Verdict::warn, std::move(text)}); };

    if (s.size() == 0) fail("no pixels to compare");
    if (s.nonFinitePixels > 0) {
        fail(std::to_string(s.nonFinitePixels) + " pixels hold NaN or infinity in a compared channel");
    }
    double maxError = s.max ? s.max->error : 0.0;
    if (s.max && maxError > t.hardFail) {
        fail("max error " + formatNumber(maxError) + " over --hardfail " + formatNumber(t.hardFail));
    }
    double failPercent = s.failPercent.value_or(0.0);
    if (s.failPixels > 0) {
        std::string over = countText(s.failPixels, failPercent) + " over --fail " + formatNumber(t.fail) +
                           (t.failRelative > 0 ? " and --failrelative " + formatNumber(t.failRelative) : "");
        if (s.failPixels <= t.allowFailures || failPercent <= t.failPercent) {
            warn(over + ", tolerated by --allowfailures " + std::to_string(t.allowFailures) +
                 " / --failpercent " + formatNumber(t.failPercent));
        } else {
            fail(over + " (allowed: " + std::to_string(t.allowFailures) + " pixels or " +
                 formatNumber(t.failPercent) + "%)");
        }
    }
    if (s.max && maxError > t.hardWarn) {
        warn("max error " + formatNumber(maxError) + " over --hardwarn " + formatNumber(t.hardWarn));
    }
    double warnPercent = s.warnPercent.value_or(0.0);
    if (s.warnPixels > 0 && warnPercent > t.warnPercent) {
        warn(countText(s.warnPixels, warnPercent) + " over --warn " + formatNumber(t.warn) +
             (t.warnRelative > 0 ? " and --warnrelative " + formatNumber(t.warnRelative) : "") +
             " (allowed: " + formatNumber(t.warnPercent) + "%)");
    }

    Decision d;
    d.verdict = !failures.empty() ? Verdict::fail : !warnings.empty() ? Verdict::warn : Verdict::pass;
    d.reasons = std::move(failures);
    d.reasons.insert(d.reasons.end(), warnings.begin(), warnings.end());
    return d;
}

}  // namespace shadecheck::compare
