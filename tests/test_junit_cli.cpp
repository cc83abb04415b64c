// End-to-end tests of `shadecheck verify --junit` as CI servers read it (README, "JUnit"):
// valid against tests/junit.xsd with every verdict in it, a warned case that passes and
// still carries its warning, classnames that do not depend on the checkout's location.
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "support/temp_dir.h"

namespace {

using shadecheck::test_support::CommandResult;
using shadecheck::test_support::readWholeFile;
using shadecheck::test_support::runCommand;
using shadecheck::test_support::TempDir;

const std::string binary = SHADECHECK_BINARY;
const std::string source = SHADECHECK_SOURCE_DIR;
const std::string schema = source + "/tests/junit.xsd";
const std::string quadInCatalog = "scenes/catalog/analytic/quad-directional.scene";
const std::string quad = source + "/" + quadInCatalog;

CommandResult shadecheck(const std::string& arguments) { return runCommand(binary + " " + arguments); }

bool xmllintInstalled() { return runCommand("command -v xmllint").exitCode == 0; }

CommandResult validate(const std::string& xml) {
    return runCommand("xmllint --noout --schema '" + schema + "' '" + xml + "'");
}

// On the flat quad, flat shading's model error is 0.058 and Phong's 2e-7 (the quad is
// the true surface), so this gate warns on flat only.
const std::string warnOnFlat = " --modes flat,phong --size 32x32 --warn-gate 'model.overall.max<0.01'";

TEST(JunitCli, ARunWithEveryVerdictValidatesAgainstTheSchema) {
    if (!xmllintInstalled()) GTEST_SKIP() << "xmllint (libxml2-utils) is not installed";
    TempDir dir("junit-schema");
    // pass (quad phong), warn (quad flat), fail (the impossible gate's phong), error (a
    // scene that does not parse); names with markup characters.
    const std::string failing =
        dir.write("q&a <fails>.scene", readWholeFile(quad) + "\nexpect phong interior.max < 0\n");
    const std::string bad = dir.write("bad \"1\".scene", "size 8 8\nsphere 0 0 0\n");
    const std::string latin1 = dir.write("latin1.scene", "size 8 8\nfr\xe9quence 1\n");  // a byte that is not UTF-8
    CommandResult r = shadecheck("verify '" + quad + "' '" + failing + "' '" + bad + "' " + latin1 + warnOnFlat +
                                 " --junit " + dir.file("v.xml"));
    EXPECT_EQ(r.exitCode, 4) << r.out << r.err;
    const std::string xml = readWholeFile(dir.file("v.xml"));
    for (const char* element : {"<failure ", "<error ", "<property name=\"shadecheck.warning.flat\""}) {
        EXPECT_NE(xml.find(element), std::string::npos) << element << " in\n" << xml;
    }
    CommandResult valid = validate(dir.file("v.xml"));
    EXPECT_EQ(valid.exitCode, 0) << valid.out << valid.err << xml;

    // The schema can fail: a testcase without its classname is refused.
    const std::string broken = std::regex_replace(xml, std::regex(" classname=\"[^\"]*\""), "",
                                                  std::regex_constants::format_first_only);
    CommandResult refused = validate(dir.write("broken.xml", broken));
    EXPECT_NE(refused.exitCode, 0) << "the schema accepted a testcase without classname";
    EXPECT_NE(refused.err.find("classname"), std::string::npos) << refused.err;
}

TEST(JunitCli, AWarnedCasePassesAndCarriesItsWarning) {
    TempDir dir("junit-warn");
    CommandResult r = shadecheck("verify " + quad + warnOnFlat + " --junit " + dir.file("v.xml"));
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    const std::string xml = readWholeFile(dir.file("v.xml"));
    // Counted as passed: no failure, no error.
    EXPECT_NE(xml.find("tests=\"2\" failures=\"0\" errors=\"0\""), std::string::npos) << xml;
    EXPECT_EQ(xml.find("<failure"), std::string::npos) << xml;
    // The name stays the mode (a test keeps its identity from run to run); the warning
    // leads its output, and its suite's properties name it for machines.
    const std::size_t flat = xml.find("name=\"flat\"");
    ASSERT_NE(flat, std::string::npos) << xml;
    EXPECT_NE(xml.find("<system-out>WARNING: model.overall.max &lt; 0.01: measured 0.05", flat), std::string::npos)
        << xml;
    // Among the suite's properties, after the provenance record (README, "Provenance").
    EXPECT_TRUE(std::regex_search(xml, std::regex("<properties>[\\s\\S]*<property name=\"shadecheck.warning.flat\" "
                                                  "value=\"model.overall.max &lt; 0.01: measured 0.05[0-9]* "
                                                  "\\(--warn-gate\\)\"/>\\s*</properties>")))
        << xml;
    EXPECT_EQ(xml.find("shadecheck.warning.phong"), std::string::npos) << xml;
    const std::size_t phong = xml.find("name=\"phong\"");
    ASSERT_NE(phong, std::string::npos) << xml;
    EXPECT_EQ(xml.find("WARNING", phong), std::string::npos) << "phong passed: " << xml;
}

TEST(JunitCli, ClassnamesAreScenePathsRelativeToTheWorkingDirectoryOrTheRoot) {
    TempDir dir("junit-classname");
    const std::string xml = dir.file("v.xml");
    auto classnameOf = [&](const std::string& command) {
        CommandResult r = runCommand(command + " --modes phong --size 32x32 --junit " + xml);
        EXPECT_EQ(r.exitCode, 0) << command << "\n" << r.out << r.err;
        std::smatch m;
        const std::string text = readWholeFile(xml);
        EXPECT_TRUE(std::regex_search(text, m, std::regex("<testcase classname=\"([^\"]*)\""))) << text;
        EXPECT_NE(text.find("<testsuite name=\"" + m.str(1) + "\""), std::string::npos) << "suite named alike: " << text;
        return m.str(1);
    };
    // The scene given by its absolute path, run from the checkout's root.
    EXPECT_EQ(classnameOf("cd '" + source + "' && " + binary + " verify " + quad), quadInCatalog);
    // Given relative to another working directory.
    EXPECT_EQ(classnameOf("cd '" + source + "/scenes' && " + binary + " verify catalog/analytic/quad-directional.scene"),
              "catalog/analytic/quad-directional.scene");
    // --junit-root names them from there, wherever the command runs.
    EXPECT_EQ(classnameOf("cd / && " + binary + " verify " + quad + " --junit-root '" + source + "/scenes/catalog'"),
              "analytic/quad-directional.scene");
    EXPECT_EQ(shadecheck("verify " + quad + " --junit-root " + dir.file("nowhere") + " --junit " + xml).exitCode, 4);
}

}  // namespace
