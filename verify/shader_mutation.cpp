#include "verify/shader_mutation.h"

#include <sstream>

#include "verify/clock.h"
#include "verify/verifier.h"

namespace shadecheck::verify {
namespace {

// The first gate of the case that did not pass; nullopt when it passed clean.
std::optional<compare::GateOutcome> firstBreach(const compare::SuiteCase& c) {
    for (const compare::GateOutcome& gate : c.gates) {
        if (gate.verdict != compare::Verdict::pass) return gate;
    }
    return std::nullopt;
}

}  // namespace

bool ShaderMutantRow::caught() const {
    for (const auto& gate : caughtBy) {
        if (gate) return true;
    }
    return false;
}

std::size_t ShaderKillMatrix::caught() const {
    std::size_t n = 0;
    for (const ShaderMutantRow& row : rows) n += row.caught();
    return n;
}

ShaderKillMatrix runShaderKillMatrix(raster::ShaderInterface shaderInterface, const std::vector<SceneInput>& inputs) {
    const Clock::time_point start = Clock::now();
    ShaderKillMatrix matrix;
    matrix.shaderInterface = shaderInterface;
    std::vector<const scenes::Scene*> scenes;
    for (const SceneInput& input : inputs) {
        std::string why = input.error;
        if (input.scene) why = raster::interfaceRefusal(shaderInterface, *input.scene);
        if (!why.empty()) {
            matrix.unread.push_back(why);
            continue;
        }
        matrix.scenes.push_back(input.path);
        scenes.push_back(&*input.scene);
    }
    Verifier verifier;
    const raster::UserProgram reference = raster::referenceProgram(shaderInterface);
    VerifySettings settings;
    checkUserProgram(settings, reference);
    // Traced once per scene: the references do not depend on the program.
    std::vector<SceneReferences> references;
    for (const scenes::Scene* scene : scenes) {
        references.push_back(traceReferences(*scene, settings));
        for (const compare::SuiteCase& c : verifier.verify(*scene, references.back(), settings)) {
            if (const auto breach = firstBreach(c)) matrix.falseAlarms.push_back(c.suite + ": " + breach->text);
        }
    }
    if (!matrix.falseAlarms.empty()) {
        matrix.seconds = msSince(start) / 1000.0;
        return matrix;
    }
    for (const raster::UserMutant& mutant : raster::userMutants(shaderInterface)) {
        const raster::UserProgram program = raster::mutantProgram(shaderInterface, mutant);
        checkUserProgram(settings, program);
        ShaderMutantRow row{&mutant, {}};
        for (std::size_t s = 0; s < scenes.size(); ++s) {
            const std::vector<compare::SuiteCase> cases = verifier.verify(*scenes[s], references[s], settings);
            row.caughtBy.push_back(firstBreach(cases.front()));
        }
        matrix.rows.push_back(std::move(row));
    }
    matrix.seconds = msSince(start) / 1000.0;
    return matrix;
}

std::string formatShaderKillMatrix(const ShaderKillMatrix& matrix) {
    std::ostringstream out;
    const std::string name(raster::toString(matrix.shaderInterface));
    out << "shader check mutation: the " << name << " catalog planted in " << raster::referenceProgram(matrix.shaderInterface).fragment.path
        << ", on " << matrix.scenes.size() << " scenes\n";
    for (const std::string& why : matrix.unread) out << "  not run: " << why << "\n";
    for (const std::string& alarm : matrix.falseAlarms) out << "  FALSE ALARM (the reference does not pass): " << alarm << "\n";
    for (std::size_t s = 0; s < matrix.scenes.size(); ++s) out << "  scene " << s + 1 << ": " << matrix.scenes[s] << "\n";
    for (const ShaderMutantRow& row : matrix.rows) {
        std::string marks;
        const compare::GateOutcome* first = nullptr;
        for (const auto& gate : row.caughtBy) {
            marks += gate ? 'X' : '.';
            if (gate && !first) first = &*gate;
        }
        out << "  " << marks << "  " << row.mutant->name;
        if (first) {
            out << ": " << first->text << "\n";
        } else {
            out << ": NOT CAUGHT on any scene (" << row.mutant->description << ")\n";
        }
    }
    out << (matrix.complete() ? "PASS" : "FAIL") << ": " << matrix.caught() << " of " << matrix.rows.size() << " "
        << name << " bugs caught";
    if (!matrix.falseAlarms.empty()) out << " (not run: the reference raises false alarms)";
    out << " (" << matrix.seconds << " s)\n";
    return out.str();
}

}  // namespace shadecheck::verify
