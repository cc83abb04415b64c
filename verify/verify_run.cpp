#include "verify/verify_run.h"

#include <algorithm>

#include "report/diff_frame.h"
#include "verify/provenance.h"
#include "verify/report_page.h"
#include "verify/shader_check.h"

namespace shadecheck::verify {

std::string caseOutputPath(const std::filesystem::path& path, const std::string& scene, const std::string& mode,
                           const std::vector<std::string>& allScenes, std::size_t caseCount) {
    if (caseCount == 1) return path.string();
    namespace fs = std::filesystem;
    std::string name = fs::path(scene).stem().string();
    std::size_t sameStem = 0;
    for (const std::string& other : allScenes) sameStem += fs::path(other).stem().string() == name;
    if (sameStem > 1) {
        name = fs::path(scene).replace_extension().string();
        std::replace(name.begin(), name.end(), '/', '-');
    }
    fs::path out = path;
    out.replace_filename(path.stem().string() + "." + name + "." + mode + path.extension().string());
    return out.string();
}

std::vector<compare::SuiteCase> casesNotRun(const SceneInput& input, const VerifySettings& settings) {
    std::string refusal;
    if (input.scene && settings.shader) refusal = raster::interfaceRefusal(settings.shader->shaderInterface, *input.scene);
    if (input.scene && refusal.empty()) return {};
    std::vector<compare::SuiteCase> cases = notRunCases(input, settings.modes);
    for (std::size_t m = 0; m < cases.size(); ++m) {
        cases[m].name = caseName(settings, settings.modes[m]);
        if (!refusal.empty()) cases[m].error = refusal;
    }
    return cases;
}

compare::SuiteReport verifyScenes(const std::vector<SceneInput>& inputs, const VerifySettings& given,
                                  const CaseDrawings& drawings, image::OutputSet& outputs) {
    KnownBugTally tally;
    VerifySettings settings = given;
    if (settings.shader && !settings.knownBugs) settings.knownBugs = &tally;
    compare::SuiteReport suite;
    Verifier verifier;
    const bool drawn = !drawings.heatmap.empty() || !drawings.diff.empty() || drawings.page;
    std::vector<std::string> paths;
    for (const SceneInput& input : inputs) paths.push_back(input.path);
    const std::size_t caseCount = inputs.size() * settings.modes.size();
    // Each case is drawn as soon as it is done, so only its frames are held.
    const CaseSink draw = [&](const compare::SuiteCase& c, const CaseFrames& frames) {
        const compare::Result& model = c.find("model")->result;
        if (!drawings.heatmap.empty()) {
            outputs.write(caseOutputPath(drawings.heatmap, c.suite, c.name, paths, caseCount),
                          [&](const std::filesystem::path& file) {
                              report::writeHeatmap(model, frames.exact, frames.raster, file, drawings.heatmapOptions);
                          });
        }
        if (!drawings.diff.empty()) {
            outputs.write(caseOutputPath(drawings.diff, c.suite, c.name, paths, caseCount),
                          [&](const std::filesystem::path& file) {
                              report::writeDiff(model, frames.exact, frames.raster, file);
                          });
        }
        if (drawings.page) addVerifiedCase(*drawings.page, c, &frames);
    };
    // A user's program that does not build stops the run before any scene is rendered.
    if (settings.shader) verifier.rasterizer().buildUserProgram(*settings.shader);
    for (const SceneInput& input : inputs) {
        const std::vector<compare::SuiteCase> notRun = casesNotRun(input, settings);
        if (!notRun.empty()) {
            if (drawings.page) {
                for (const compare::SuiteCase& c : notRun) addVerifiedCase(*drawings.page, c, nullptr);
            }
            suite.cases.insert(suite.cases.end(), notRun.begin(), notRun.end());
            continue;
        }
        for (compare::SuiteCase& c : verifier.verify(*input.scene, settings, drawn ? draw : CaseSink{})) {
            dropPixelClasses(c);
            suite.cases.push_back(std::move(c));
        }
    }
    // Taken after the scenes: it asks GL what it is, and a first scene's traces run while
    // GL loads (Verifier::verify).
    suite.provenance = runProvenance();
    if (drawings.page) drawings.page->setProvenance(suite.provenance);
    if (settings.knownBugs == &tally) {
        const std::string summary = tally.summary(settings.shader->shaderInterface);
        if (!summary.empty()) suite.notes.push_back(summary);
    }
    if (drawings.page) drawings.page->setRunNotes(suite.notes);
    return suite;
}

}  // namespace shadecheck::verify
