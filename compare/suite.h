// Many gated comparisons in one run (verify's scenes x modes), the input of its reports.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "compare/gate.h"
#include "compare/result.h"
#include "compare/verdict.h"
#include "image/provenance.h"

namespace shadecheck::compare {

// One comparison of a case, under the name gates use to pick it ("implementation").
struct NamedComparison {
    std::string name;
    std::string referenceName;  // what the reference frame is: "trace phong", a path
    std::string testName;
    Result result;
};

// One test case of a run: in verify, one scene in one shading mode.
struct SuiteCase {
    std::string suite;  // in verify, the scene file
    std::string name;   // in verify, the shading mode
    std::vector<NamedComparison> comparisons;
    std::vector<GateOutcome> gates;
    std::vector<std::pair<std::string, double>> timingsMs;  // stage name, milliseconds
    std::vector<std::string> notes;  // one line each, e.g. which effects were left out
    // Why the case could not be run, one line ("bad.scene:3:14: ..."); empty when it ran.
    // A case with an error has no comparisons, gates or timings.
    std::string error;
    // What produced this case beyond what its run shares (SuiteReport::provenance): in
    // verify, the scene file and its SHA-256, the shader sources' SHA-256.
    image::Provenance provenance;

    // A case that could not be run, for the reports of a run that went on without it.
    static SuiteCase notRun(std::string suite, std::string name, std::string error);

    // Null when the case has no comparison of that name.
    const NamedComparison* find(std::string_view comparison) const;

    // error when the case has an error; else the worst gate verdict, pass when there are
    // no gates. A case's comparisons' own idiff verdicts do not count: in a suite, only
    // gates decide.
    Verdict verdict() const;
};

// Evaluates each gate on the comparison it names and appends the outcomes. A gate whose
// comparison the case lacks (or whose comparison is empty) is breached: it cannot be
// measured, and a gate never passes on a figure it does not have.
void applyGates(SuiteCase& suiteCase, std::span<const Gate> gates);

struct SuiteReport {
    std::vector<SuiteCase> cases;
    // What produced every case of the run: the build, the machine, the engines.
    image::Provenance provenance;
    // One line each about the run as a whole, which no one case can say (the shader
    // check's diagnosis over all its scenes).
    std::vector<std::string> notes;

    Verdict verdict() const;  // the worst case verdict; pass for no cases
    std::size_t count(Verdict verdict) const;  // the cases with that verdict
};

}  // namespace shadecheck::compare
