// The HTML report in a real browser: `shadecheck report` writes a page, headless
// Chromium opens it from disk with #selftest (the page's own check: every case drawn,
// the swap control used and its effect verified, the values under the cursor, a region
// zoomed to, the animation stepped) and dumps the DOM, where the check writes its
// verdict; Chromium's log must hold no console message (the page logs nothing unless
// something failed). A screenshot is saved for people to look at. Skipped when Chromium
// is not installed (Debian package `chromium`, scripts/packages.txt). A second test clicks
// through the lecture's report with tests/browser/click_through.mjs (node, Debian package
// `nodejs`).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/run_command.h"

namespace {

using shadecheck::test_support::CommandResult;
using shadecheck::test_support::readWholeFile;
using shadecheck::test_support::runCommand;
namespace fs = std::filesystem;

const std::string binary = SHADECHECK_BINARY;
const std::string catalog = std::string(SHADECHECK_SOURCE_DIR) + "/scenes/catalog/";
const fs::path output = SHADECHECK_BROWSER_OUTPUT;

// $SHADECHECK_CHROMIUM, else chromium or chromium-browser on the PATH.
std::optional<fs::path> findChromium() {
    if (const char* chosen = std::getenv("SHADECHECK_CHROMIUM"); chosen && *chosen) return fs::path(chosen);
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        for (const char* name : {"chromium", "chromium-browser"}) {
            const fs::path candidate = fs::path(dir) / name;
            std::error_code error;
            if (fs::is_regular_file(candidate, error) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
        }
    }
    return std::nullopt;
}

// Headless, from disk; --no-sandbox because CI runs as root; a fresh profile each time
// so no earlier run's state leaks in; virtual time lets the page's asynchronous decoding
// finish before the DOM is dumped or the screenshot taken.
std::string chromium(const fs::path& browser, const fs::path& profile, const std::string& what, const std::string& url) {
    return "'" + browser.string() + "' --headless --no-sandbox --disable-gpu --no-first-run --disable-extensions " +
           "--disable-dev-shm-usage --enable-logging=stderr --v=0 --user-data-dir='" + profile.string() + "' " +
           "--virtual-time-budget=20000 --window-size=1600,1000 " + what + " '" + url + "'";
}

// Chromium logs each console message, whatever its level, and each uncaught exception
// as a line "[...:INFO:CONSOLE:LINE] "message", source: URL (LINE)" (older versions:
// "CONSOLE(LINE)"). The page writes to the console only when something failed.
std::vector<std::string> consoleLines(const std::string& log) {
    std::vector<std::string> found;
    std::stringstream lines(log);
    std::string line;
    while (std::getline(lines, line)) {
        if (line.find(":CONSOLE") != std::string::npos) {
            found.push_back(line);
        }
    }
    return found;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& line : lines) out += line + "\n";
    return out;
}

TEST(ReportInBrowser, LoadsWithoutErrorsAndPassesItsSelfCheck) {
    const std::optional<fs::path> browser = findChromium();
    if (!browser) GTEST_SKIP() << "chromium is not installed (Debian package 'chromium'): the page was not opened";

    fs::remove_all(output);
    fs::create_directories(output);
    // Two scenes so that the navigation, the shared reference and the suite switch are
    // exercised; Gouraud first, whose frames differ from trace exact visibly. A third
    // that cannot be read: its cases are on the page as not run (exit 4).
    const CommandResult report = runCommand(binary + " report " + catalog + "artifacts/missed-highlight.scene " +
                                            catalog + "artifacts/highlight-smear.scene missing.scene --size 200x200 " +
                                            "--modes gouraud,phong --orbit-light 5 -q -o '" + output.string() + "'");
    ASSERT_EQ(4, report.exitCode) << report.out << report.err;
    const fs::path page = output / "index.html";
    ASSERT_TRUE(fs::exists(page));
    const std::string url = "file://" + page.string() + "#selftest";

    const CommandResult dom = runCommand(chromium(*browser, output / "profile-dom", "--dump-dom", url));
    std::ofstream(output / "dom.html") << dom.out;
    std::ofstream(output / "chromium.log") << dom.err;
    ASSERT_EQ(0, dom.exitCode) << dom.err;
    EXPECT_EQ("", joined(consoleLines(dom.err))) << "console messages (see " << (output / "chromium.log") << ")";
    // The expected elements, in the DOM as the script left it.
    for (const char* id : {"id=\"swap\"", "id=\"flicker\"", "id=\"panel-a\"", "id=\"panel-b\"", "id=\"panel-heat\"",
                           "id=\"readout\"", "id=\"regions\"", "id=\"gates\"", "id=\"stats\"", "class=\"case-button",
                           "class=\"extra animation\"", "class=\"region\"", "class=\"case-button error",
                           "6 cases: 4 pass, 0 warn, 0 fail, 2 not run"}) {
        EXPECT_NE(std::string::npos, dom.out.find(id)) << id;
    }
    const std::size_t verdict = dom.out.find("selftest: ");
    ASSERT_NE(std::string::npos, verdict) << "the self-check did not finish (see " << (output / "dom.html") << ")";
    const std::string line = dom.out.substr(verdict, dom.out.find('<', verdict) - verdict);
    EXPECT_TRUE(line.starts_with("selftest: pass")) << line;

    const fs::path screenshot = output / "screenshot.png";
    const CommandResult shot =
        runCommand(chromium(*browser, output / "profile-shot", "--screenshot='" + screenshot.string() + "'", url));
    ASSERT_EQ(0, shot.exitCode) << shot.err;
    EXPECT_EQ("", joined(consoleLines(shot.err)));
    const std::string png = readWholeFile(screenshot);
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ("\x89PNG", png.substr(0, 4));
    std::cout << "screenshot: " << screenshot.string() << "\n";
}

// node, where the click-through script (tests/browser/click_through.mjs) runs: on the PATH.
std::optional<fs::path> findNode() {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const fs::path candidate = fs::path(dir) / "node";
        std::error_code error;
        if (fs::is_regular_file(candidate, error) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return std::nullopt;
}

// The lecture scene and the artifact scenes, as the demo reports them (fewer orbit
// frames), clicked through at 1920 x 1080 as a person would: the first view, a region,
// Swap, Flicker, zoom, the orbit (the script's checks, its screenshots in the output
// folder). The page opens on the case that teaches most: Gouraud missing the coarse
// sphere's highlight (its load time is printed).
TEST(ReportInBrowser, ClickThroughTheLecturesReport) {
    const std::optional<fs::path> browser = findChromium();
    if (!browser) GTEST_SKIP() << "chromium is not installed (Debian package 'chromium'): the page was not opened";
    const std::optional<fs::path> node = findNode();
    if (!node) GTEST_SKIP() << "node is not installed (Debian package 'nodejs'): the page was not clicked through";
    // The script speaks the DevTools protocol over node's own WebSocket (node 20.10 and
    // later, behind --experimental-websocket; Debian 12's node 18 has none).
    if (runCommand("'" + node->string() + "' --experimental-websocket -e \"process.exit(typeof WebSocket === 'function' ? 0 : 3)\"")
            .exitCode != 0) {
        GTEST_SKIP() << "this node has no WebSocket (node 20.10 or later needed): the page was not clicked through";
    }

    const fs::path folder = output / "click-through";
    fs::remove_all(folder);
    fs::create_directories(folder);
    const CommandResult report =
        runCommand(binary + " report " + catalog + "lecture/mytest3.scene " + catalog + "artifacts/*.scene " +
                   "--orbit-light 8 -q -o '" + folder.string() + "'");
    ASSERT_LE(report.exitCode, 2) << report.out << report.err;
    const std::string script = std::string(SHADECHECK_SOURCE_DIR) + "/tests/browser/click_through.mjs";
    const CommandResult clicked = runCommand("'" + node->string() + "' --experimental-websocket '" + script + "' '" +
                                             browser->string() + "' '" + (folder / "index.html").string() + "' '" +
                                             folder.string() + "' 1920x1080");
    std::ofstream(folder / "click-through.json") << clicked.out;
    EXPECT_EQ(0, clicked.exitCode) << clicked.out << clicked.err;
    EXPECT_NE(std::string::npos, clicked.out.find("\"suite\":\"" + catalog + "artifacts/missed-highlight.scene\",\"name\":\"gouraud\""))
        << clicked.out;
    // The load time is reported, not gated: a timed assertion fails on a loaded machine
    // (README, "the report page", has the measured figures).
    const std::size_t at = clicked.out.find("\"readyInPageMs\":");
    ASSERT_NE(std::string::npos, at) << clicked.out;
    std::cout << "ready in " << std::stod(clicked.out.substr(at + 16)) << " ms\n";
    for (const char* shot : {"1-first-view.png", "2-region.png", "3-swap.png", "4-zoom.png", "5-orbit.png"}) {
        EXPECT_TRUE(fs::exists(folder / shot)) << shot;
    }
    std::cout << "screenshots: " << folder.string() << "\n";
}

}  // namespace
