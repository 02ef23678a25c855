// The commands shown in the README and in docs/ run as shown (so the manual cannot drift from the
// program). In a page, every ```sh block's lines are commands that must exit 0, and every
// ```console block holds "$ command" lines, each followed by exactly the stdout it prints and,
// for a non-zero status, a last line "[exit N]". A line ending in "\" continues on the next.
// Other blocks (```shell: the build commands CI runs; ```text, ```json, ```cmake) are not run.
// The blocks of one page run in order in one scratch directory, where `examples` links to the
// repository's examples/ and `regrasp` is the program under test.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_program.hpp"

namespace regrasp::test {
namespace {

namespace fs = std::filesystem;

struct DocCommand {
  int line = 0;  // in the page, 1-based
  std::string command;
  bool check_output = false;
  std::string expected_out;
  int expected_status = 0;
};

// The runnable commands of a Markdown page.
std::vector<DocCommand> doc_commands(const fs::path& page) {
  std::ifstream in(page);
  std::vector<DocCommand> commands;
  std::string fence;       // "sh", "console", or another language while inside a block
  std::size_t indent = 0;  // of the fence: a block in a list item is indented with it
  bool inside = false, continued = false;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::size_t first = line.find_first_not_of(' ');
    if (first != std::string::npos && line.compare(first, 3, "```") == 0) {
      inside = !inside;
      fence = inside ? line.substr(first + 3) : "";
      indent = first;
      continued = false;
      continue;
    }
    if (inside)
      line.erase(0, std::min(indent, line.find_first_not_of(' ') == std::string::npos ? line.size()
                                                                                      : line.find_first_not_of(' ')));
    if (!inside || (fence != "sh" && fence != "console")) continue;
    if (continued) {
      commands.back().command += '\n' + line;
      continued = !line.empty() && line.back() == '\\';
      continue;
    }
    if (fence == "sh") {
      if (line.empty() || line[0] == '#') continue;
      commands.push_back(DocCommand{number, line, false, "", 0});
    } else if (line.rfind("$ ", 0) == 0) {
      commands.push_back(DocCommand{number, line.substr(2), true, "", 0});
    } else if (!commands.empty() && commands.back().check_output) {
      if (line.rfind("[exit ", 0) == 0)
        commands.back().expected_status = std::stoi(line.substr(6));
      else
        commands.back().expected_out += line + '\n';
    }
    continued = !line.empty() && line.back() == '\\';
  }
  return commands;
}

std::vector<std::string> doc_pages() {
  std::vector<std::string> pages{"README.md"};
  std::vector<std::string> docs;
  for (const auto& entry : fs::directory_iterator(fs::path(REGRASP_SOURCE_DIR) / "docs"))
    if (entry.path().extension() == ".md") docs.push_back("docs/" + entry.path().filename().string());
  std::sort(docs.begin(), docs.end());
  pages.insert(pages.end(), docs.begin(), docs.end());
  return pages;
}

class DocsExamples : public ::testing::TestWithParam<std::string> {};

TEST_P(DocsExamples, EveryCommandRunsAsShown) {
  const fs::path page = fs::path(REGRASP_SOURCE_DIR) / GetParam();
  std::string name = GetParam();
  for (char& c : name)
    if (c == '/' || c == '.') c = '_';
  const fs::path dir = scratch("docs_" + name);
  fs::create_directory_symlink(fs::path(REGRASP_SOURCE_DIR) / "examples", dir / "examples");
  fs::create_directories(dir / "bin");
  fs::create_symlink(REGRASP_PROGRAM, dir / "bin" / "regrasp");
  for (const DocCommand& c : doc_commands(page)) {
    {
      std::ofstream script(dir / "command.sh");
      script << "cd '" << dir.string() << "' && PATH='" << (dir / "bin").string() << "':\"$PATH\"\n"
             << c.command << '\n';
    }
    const std::string run = "sh '" + (dir / "command.sh").string() + "' > '" + (dir / "out").string() + "' 2> '" +
                            (dir / "err").string() + "'";
    const int raw = std::system(run.c_str());
    const int status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    const std::string where = GetParam() + ":" + std::to_string(c.line) + ": " + c.command;
    EXPECT_EQ(status, c.expected_status) << where << "\nstderr: " << read_text(dir / "err");
    if (c.check_output) {
      EXPECT_EQ(read_text(dir / "out"), c.expected_out) << where;
    }
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Pages, DocsExamples, ::testing::ValuesIn(doc_pages()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string n = param.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(DocsExamples, TheReadmeShowsCommandsThatAreChecked) {
  const auto commands = doc_commands(fs::path(REGRASP_SOURCE_DIR) / "README.md");
  int checked = 0;
  for (const auto& c : commands) checked += c.check_output;
  EXPECT_GE(commands.size(), 6u);
  EXPECT_GE(checked, 3);
}

}  // namespace
}  // namespace regrasp::test
