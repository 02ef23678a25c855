// Hostile and careless inputs, each test named after its input: the program never crashes,
// never loses an answer it has given, and refuses what it cannot answer with a message that
// names what and where, and the documented exit status (docs/cli.md, "Bad input").
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

#include "run_program.hpp"
#include "under_sanitizer.hpp"

namespace regrasp {
namespace {

using nlohmann::json;
using test::run_regrasp;

// A grasp query that is answered `valid` (P1 at d/25, the grasp of docs/cli.md).
std::string good(const std::string& id) {
  return R"({"id":")" + id + R"(","query":"grasp","polygon":"P1","radius":{"factor":25},"grasp":[0.1,0.3,0.6,0.8]})";
}

// Runs `check` on `lines`, and asserts that every line got an answer line, the good ones
// answered; returns the answer to line `bad` (1-based).
json answer_between_good_lines(const std::string& bad_line, const std::string& options = "") {
  const auto run = run_regrasp("check " + options, good("before") + "\n" + bad_line + "\n" + good("after") + "\n");
  EXPECT_EQ(run.status, 1) << run.err;
  const auto lines = run.lines();
  EXPECT_EQ(lines.size(), 3u) << run.out;
  if (lines.size() != 3) return json();
  EXPECT_EQ(json::parse(lines[0])["id"], "before");
  EXPECT_EQ(json::parse(lines[0])["verdict"], "valid");
  EXPECT_EQ(json::parse(lines[2])["id"], "after");
  EXPECT_EQ(json::parse(lines[2])["verdict"], "valid");
  const json a = json::parse(lines[1]);
  EXPECT_TRUE(a.contains("error")) << lines[1];
  EXPECT_EQ(a.value("error", "").rfind("line 2: ", 0), 0u) << lines[1];
  return a;
}

TEST(HostileCheckLine, InvalidUtf8InAnId) {
  const json a = answer_between_good_lines("{\"id\":\"\xff\"}");
  EXPECT_TRUE(a["id"].is_null());
  EXPECT_NE(a["error"].get<std::string>().find("UTF-8"), std::string::npos) << a;
}

TEST(HostileCheckLine, SixtyFiveThousandNestedBracketsInIdPolygonAndRadius) {
  const std::string deep = std::string(65000, '[') + std::string(65000, ']');
  for (const char* field : {"id", "polygon", "radius"}) {
    const json a = answer_between_good_lines(std::string("{\"") + field + "\":" + deep + "}");
    EXPECT_NE(a["error"].get<std::string>().find("nested deeper than 64"), std::string::npos) << a;
  }
}

TEST(HostileCheckLine, ALineLongerThanMaxLineBytes) {
  const json a = answer_between_good_lines("[" + std::string(5000, '1') + "]", "--max-line-bytes 1000");
  EXPECT_EQ(a["error"], "line 2: longer than 1000 bytes (--max-line-bytes)");
  EXPECT_EQ(run_regrasp("check --max-line-bytes 0", "").status, 2);
}

TEST(HostileCheckLine, AListOfMoreThanAMillionEntries) {
  // Long lists are bounded as well (destroying a parsed value needs room in proportion to its
  // longest list, kept in reserve for after a failure): refused before it is parsed.
  std::string zeros;
  for (int k = 0; k <= 1000000; ++k) zeros += k ? ",0" : "0";
  const json a = answer_between_good_lines(R"({"id":"long","query":"grasp","polygon":[)" + zeros + "]}");
  EXPECT_EQ(a["error"], "line 2: polygon: a list of more than 10^6 entries");
  EXPECT_EQ(a["id"], nullptr);  // refused before the line is parsed: its id is not read
}

TEST(HostileCheckLine, ANumberOfAHundredThousandDigits) {
  // 10^5 digits took 88 s a line; over --max-digits (4000) the line is refused at once, naming
  // the field and the limit, and a raised limit lets it through.
  const std::string line = R"({"id":"big","query":"grasp","polygon":"P1","radius":{"factor":")" +
                           std::string(100000, '7') + R"("},"grasp":[0.1,0.3,0.6,0.8]})";
  const json a = answer_between_good_lines(line);
  EXPECT_EQ(a["id"], "big");
  EXPECT_EQ(a["error"],
            "line 2: radius.factor: an exact number of 100000 digits, over the limit of 4000 (--max-digits)");
  const json e = answer_between_good_lines(R"({"id":"e","query":"grasp","polygon":"P1","radius":"1e-5000",)"
                                           R"("grasp":[0.1,0.3,0.6,0.8]})");
  EXPECT_NE(e["error"].get<std::string>().find("5001 digits"), std::string::npos) << e;
  const auto raised = run_regrasp("check --max-digits 200000", line + "\n");
  EXPECT_EQ(raised.status, 1) << raised.err;  // answered: a radius factor too large for P1's fingers
  EXPECT_EQ(raised.out.find("--max-digits"), std::string::npos) << raised.out;
  EXPECT_EQ(run_regrasp("check --max-digits 0", "").status, 2);
}

TEST(HostileCheckLine, FortyVerticesWithDistinctFourThousandDigitDenominators) {
  // Each coordinate within --max-digits, but their common denominator — the vertex mean's —
  // grows with every distinct one (2,000 such vertices: 8·10^6 digits, 165 s a line): refused,
  // naming the polygon.
  std::string polygon = "[";
  for (int k = 0; k < 40; ++k) {
    // Denominators 10^3990 + 10 + k: far from sharing their factors, they multiply past 4000 digits.
    const std::string den = "1" + std::string(3988, '0') + std::to_string(10 + k);
    polygon += std::string(k ? "," : "") + "[\"" + std::to_string(k * k) + "/" + den + "\",\"" + std::to_string(k) +
               "/" + den + "\"]";
  }
  polygon += "]";
  const json a = answer_between_good_lines(R"({"id":"p","query":"grasp","polygon":)" + polygon +
                                           R"(,"radius":{"factor":25},"grasp":[0.1,0.3,0.6,0.8]})");
  EXPECT_EQ(a["error"],
            "line 2: polygon: the vertices' common denominator (the vertex mean's, the centre of rotation) "
            "has more than 4000 digits (--max-digits)");
}

TEST(HostileCheckLine, ASampledSequentialRegraspAtRadiusFactor1e7) {
  // Millions of samples in each of 96 stages: over --max-samples, an error naming it.
  const json a = answer_between_good_lines(
      R"({"id":"s","query":"regrasp","method":"sequential","polygon":"P1","radius":{"factor":1e7},)"
      R"("from":[0.03,0.30,0.52,0.74],"to":[0.05,0.32,0.55,0.76]})",
      "--backend sampled");
  EXPECT_NE(a["error"].get<std::string>().find("more than 1000000 is refused (--max-samples)"), std::string::npos) << a;
  EXPECT_EQ(run_regrasp("check --max-samples 0", "").status, 2);
  EXPECT_EQ(run_regrasp("check --cache-bytes -1", "").status, 2);
}

// The peak resident memory (kB) of running `command` in a shell, measured in a child process of
// its own so that no earlier run of this test binary counts.
long peak_kilobytes(const std::string& command) {
  int pipe_ends[2];
  if (::pipe(pipe_ends) != 0) return -1;
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(pipe_ends[0]);
    (void)std::system(command.c_str());
    rusage usage{};
    ::getrusage(RUSAGE_CHILDREN, &usage);
    const long kb = usage.ru_maxrss;
    (void)!::write(pipe_ends[1], &kb, sizeof kb);
    ::_exit(0);
  }
  ::close(pipe_ends[1]);
  long kb = -1;
  (void)!::read(pipe_ends[0], &kb, sizeof kb);
  ::close(pipe_ends[0]);
  ::waitpid(child, nullptr, 0);
  return kb;
}

TEST(HostileCheckLine, SixteenMegabytesOfNumbersInAGrasp) {
  // 16 MB of numbers where four are expected: refused by the first pass over the text, before
  // the 8 million numbers are parsed (which took about 290 MB, 18 bytes a byte of the line).
  const auto dir = test::scratch("megabytes");
  {
    std::ofstream f(dir / "in");
    f << R"({"id":"x","query":"grasp","grasp":[)";
    for (int k = 0; k < 8000000; ++k) f << "1,";
    f << "1]}\n" << good("after") << "\n";
  }
  const long kb = peak_kilobytes("'" + std::string(REGRASP_PROGRAM) + "' check '" + (dir / "in").string() + "' > '" +
                                 (dir / "out").string() + "'");
  const auto lines = test::ProgramRun{0, test::read_text(dir / "out"), ""}.lines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(json::parse(lines[0])["error"], "line 1: grasp: an array of more than 8 entries");
  EXPECT_EQ(json::parse(lines[1])["verdict"], "valid");
  EXPECT_GT(kb, 0);
  // The program under AddressSanitizer keeps freed memory in quarantine and doubles the parse.
#if defined(__SANITIZE_ADDRESS__)
  const long limit_mb = 400;
#else
  const long limit_mb = 160;
#endif
  EXPECT_LT(kb, limit_mb * 1024) << "peak " << kb / 1024 << " MB for a 16 MB line";
  std::filesystem::remove_all(dir);
}

TEST(HostileCheckLine, AKeyGivenTwice) {
  const json a = answer_between_good_lines(R"({"id":"a","id":"b","query":"grasp"})");
  EXPECT_EQ(a["error"], "line 2: the key \"id\" appears twice in one object");
}

TEST(HostileCheckLine, ANulByteInsideALine) {
  const json a = answer_between_good_lines(std::string("{\"id\":\"a\"\0,\"query\":\"grasp\"}", 25));
  EXPECT_EQ(a["error"], "line 2: a NUL byte at byte 10");
}

TEST(HostileCheckLine, AnIdThatIsNotAString) {
  // The error echoes an id only when it is a string (anything else might be huge or unprintable).
  const json a = answer_between_good_lines(R"({"id":[1,2],"query":"grasp"})");
  EXPECT_TRUE(a["id"].is_null());
  EXPECT_EQ(a["error"], "line 2: id: expected a string");
}

TEST(HostileCheckLine, APolygonObjectWithVerticesAsInPolygonFiles) {
  const auto run = run_regrasp(
      "check",
      R"({"id":"v","query":"grasp","polygon":{"vertices":[[0,0],[4,0],[4,2],[0,2]]},"radius":"1/10","grasp":[0.1,0.3,0.6,0.8]})"
      "\n"
      R"({"id":"w","query":"grasp","polygon":{"vertex":[[0,0],[4,0],[4,2],[0,2]]},"radius":"1/10","grasp":[0.1,0.3,0.6,0.8]})"
      "\n");
  const auto lines = run.lines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_TRUE(json::parse(lines[0]).contains("verdict")) << lines[0];
  EXPECT_EQ(json::parse(lines[1])["error"],
            "line 2: polygon: unknown key \"vertex\" (the keys are \"vertices\", \"name\", \"description\")");
}

// A shell command run with the program as `$R`, its exit status and its stderr.
test::ProgramRun run_shell(const std::string& command) {
  const auto dir = test::scratch("shell");
  const std::string cmd =
      "R='" + std::string(REGRASP_PROGRAM) + "'; " + command + " 2> '" + (dir / "err").string() + "'";
  const int raw = std::system(cmd.c_str());
  test::ProgramRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.err = test::read_text(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

TEST(HostileCheckStream, ALineThatExhaustsAnAddressSpaceLimit) {
#ifdef REGRASP_UNDER_ASAN
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: no ulimit -v can be set under it";
#endif
  // A polygon of 9·10^5 vertices under a 300 MB address space: the line is "out of memory" with
  // its id — not the abort of a library's allocator, and not "id": null — and the next one is
  // answered.
  const auto dir = test::scratch("oom");
  {
    std::ofstream in(dir / "in");
    in << R"({"id":"huge","query":"grasp","radius":1,"grasp":[0.1,0.35,0.55,0.8],"polygon":[)";
    for (long k = 0; k < 900000; ++k) in << (k ? ",[" : "[") << k << ',' << k * k << ']';
    in << "]}\n" << good("after") << '\n';
  }
  const auto run = run_shell("ulimit -v 300000; \"$R\" check --max-line-bytes 30000000 '" + (dir / "in").string() +
                             "' > '" + (dir / "out").string() + "'");
  const auto lines = test::ProgramRun{run.status, test::read_text(dir / "out"), run.err}.lines();
  std::filesystem::remove_all(dir);
  EXPECT_EQ(run.status, 1) << run.err;
  ASSERT_EQ(lines.size(), 2u) << run.err;
  EXPECT_EQ(lines[0], R"({"error":"line 1: out of memory answering this line","id":"huge"})");
  EXPECT_EQ(json::parse(lines[1])["verdict"], "valid");
}

TEST(HostileCheckStream, AClosedStandardInput) {
  const auto dir = test::scratch("closed");
  const auto run = run_shell("\"$R\" check <&- > '" + (dir / "out").string() + "'");
  std::filesystem::remove_all(dir);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("the standard input: it is closed"), std::string::npos) << run.err;
}

TEST(HostileCheckStream, AnOutputThatCannotBeWritten) {
  // A file-size limit of one block (SIGXFSZ ignored, so the write fails with EFBIG): the answers
  // that fit are written, then exit 2 with a message, not a silent 0.
  const auto dir = test::scratch("full");
  std::string input;
  for (int k = 0; k < 40; ++k) {
    input += good(std::to_string(k));
    input += '\n';
  }
  { std::ofstream(dir / "in") << input; }
  const auto run = run_shell("ulimit -f 1; trap '' XFSZ; \"$R\" check '" + (dir / "in").string() + "' > '" +
                             (dir / "out").string() + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("cannot write the answers"), std::string::npos) << run.err;
  std::filesystem::remove_all(dir);
}

TEST(HostileCheckStream, AnyCommandsOutputThatCannotBeWritten) {
  // graph --json into a file of at most one block: exit 2 and a message, not a silent 0.
  const auto dir = test::scratch("full_graph");
  const auto run = run_shell("ulimit -f 1; trap '' XFSZ; \"$R\" graph --backend sampled --grasps 30 --json > '" +
                             (dir / "out").string() + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("cannot write the output"), std::string::npos) << run.err;
  std::filesystem::remove_all(dir);
}

TEST(HostileCheckStream, ADirectoryAsTheInputFile) {
  const auto dir = test::scratch("dir_input");
  const auto run = run_regrasp("check " + dir.string());
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("it is a directory"), std::string::npos) << run.err;
  std::filesystem::remove_all(dir);
}

TEST(HostileCheckStream, ADirectoryAsTheStandardInput) {
  // `check < DIR` read as an empty input exited 0; every line-reading command says so instead.
  const auto dir = test::scratch("dir_stdin");
  for (const std::string command : {"check", "explain"}) {
    const auto run = run_shell("\"$R\" " + command + " < '" + dir.string() + "' > /dev/null");
    EXPECT_EQ(run.status, 2) << command;
    EXPECT_NE(run.err.find("cannot read the standard input: it is a directory"), std::string::npos) << run.err;
  }
  std::filesystem::remove_all(dir);
}

TEST(HostileCheckStream, VersionAndHelpIntoAFullDevice) {
  // Written to /dev/full (every write fails with ENOSPC): exit 2 and a message, not a silent 0.
  for (const std::string flag : {"--version", "--help"}) {
    const auto run = run_shell("\"$R\" " + flag + " > /dev/full");
    EXPECT_EQ(run.status, 2) << flag;
    EXPECT_NE(run.err.find("cannot write the output"), std::string::npos) << run.err;
  }
}

TEST(HostileFiles, ADirectoryAsPolygonEnvironmentOrStudyPolygon) {
  const auto dir = test::scratch("dir_files");
  for (const std::string& args :
       {"draw --polygon " + dir.string() + " --out " + (dir / "x.svg").string(),
        "draw --environment " + dir.string() + " --out " + (dir / "x.svg").string(),
        "study sampling --polygons " + dir.string() + " --runs 1 --grasps 4 --out " + (dir / "s").string()}) {
    const auto run = run_regrasp(args);
    EXPECT_EQ(run.status, 2) << args << "\n" << run.err;
    EXPECT_NE(run.err.find(dir.string() + ": is a directory, not a file"), std::string::npos) << run.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "x.svg"));
  EXPECT_FALSE(std::filesystem::exists(dir / "s"));
  std::filesystem::remove_all(dir);
}

TEST(HostileFiles, ASymlinkLoopAndAnOverlongPathInStudyMerge) {
  const auto dir = test::scratch("loop");
  std::filesystem::create_symlink(dir / "b", dir / "a");
  std::filesystem::create_symlink(dir / "a", dir / "b");
  const auto loop = run_regrasp("study merge " + (dir / "a").string() + " --out " + (dir / "m").string());
  EXPECT_EQ(loop.status, 2) << loop.err;
  EXPECT_NE(loop.err.find((dir / "a").string() + ": Too many levels of symbolic links"), std::string::npos) << loop.err;
  const auto polygon = run_regrasp("draw --polygon " + (dir / "a").string() + " --out " + (dir / "x.svg").string());
  EXPECT_EQ(polygon.status, 2) << polygon.err;
  EXPECT_NE(polygon.err.find("Too many levels of symbolic links"), std::string::npos) << polygon.err;
  const auto overlong =
      run_regrasp("study merge " + (dir / std::string(300, 'x')).string() + " --out " + (dir / "m").string());
  EXPECT_EQ(overlong.status, 2) << overlong.err;
  EXPECT_NE(overlong.err.find("File name too long"), std::string::npos) << overlong.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m"));
  std::filesystem::remove_all(dir);
}

TEST(HostileOptions, TenThousandThreads) {
  for (const char* args : {"graph --threads 10000", "study sampling --threads 10000", "graph --threads -1"}) {
    const auto run = run_regrasp(args);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_NE(run.err.find("--threads: must be 0 (all cores) to 1024"), std::string::npos) << run.err;
  }
}

TEST(HostileOptions, NanPlacementsHexStartsInfiniteSdNegativeSeedsAndRepeatedMethods) {
  const std::string grasps = " --start-grasp 0.1,0.3,0.6,0.8 --goal-grasp 0.1,0.3,0.6,0.8";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"draw --environment cluttered --placement nan,nan,nan --out never.svg",
       "--placement x: \"nan\" is not a finite decimal number"},
      {"plan --start 15,20,0x --goal 1,1,0" + grasps, "--start theta: \"0x\" is not a finite decimal number"},
      {"plan --start 15,20,0 --goal 1,1,inf" + grasps, "--goal theta: \"inf\" is not a finite decimal number"},
      {"plan --sd inf --start 15,20,0 --goal 1,1,0" + grasps, "--sd: \"inf\" is not a finite decimal number"},
      {"plan --sd -1 --start 15,20,0 --goal 1,1,0" + grasps, "--sd: must be a positive finite number"},
      {"graph --seed -1", "--seed: \"-1\" is not a whole number from 0 to 2^64 - 1"},
      {"study sampling --seed 18446744073709551616 --out never", "--seed: 18446744073709551616 is more than 2^64 - 1"},
      {"roadmap --methods Sp,Mp,Sp", "--methods: Sp is given twice"},
      // Options that were taken and ignored or wrapped (issue 31's silent values).
      {"conformance generate --out never --seed -1 --size 1",
       "--seed: \"-1\" is not a whole number from 0 to 2^64 - 1"},
      {"reproduce --quick --polygons P1,P1 --out never", "--polygons: P1 is given twice"},
      {"draw --polygon P1 --grasp 0.1,0.3,0.5,0.7 --placement 1,2,3 --out never.svg",
       "--placement: places the body in a workspace; give --environment too"},
      {"roadmap --backend sampled --nearest 5", "--nearest: only with --neighbourhood nearest"},
      {"draw --environment cluttered --grasp 0.1,0.3,0.5,0.7 --placement -1e308,0,0 --out never.svg",
       "--placement: the point (-1e308,0,0) lies outside the workspace's bounds"},
      // Numbers' messages say what is wrong, and quote a long number by its start.
      {"check --sd 5e-324", "--sd: \"5e-324\" is nearer zero than a double holds in full"},
      {"check --sd ' 0.1'", "--sd: \" 0.1\" is not a finite decimal number"},
      {"plan --sd " + std::string(1000, '1') + " --start 15,20,0 --goal 1,1,0" + grasps,
       "--sd: \"" + std::string(40, '1') + "…\" (1000 characters) is beyond the range of a double"}};
  for (const auto& [args, message] : cases) {
    const auto run = run_regrasp(args);
    EXPECT_EQ(run.status, 2) << args << "\n" << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos) << args << "\n" << run.err;
  }
}

TEST(HostileFiles, EnvironmentBoundsOf1e400) {
  const auto dir = test::scratch("bounds");
  { std::ofstream(dir / "env.json") << R"({"bounds": [[0, 0], ["1e400", 100]], "obstacles": []})"; }
  const auto run =
      run_regrasp("draw --environment " + (dir / "env.json").string() + " --out " + (dir / "x.svg").string());
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("bounds xmax ≈1e+400 is too large for double precision"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.svg"));
  std::filesystem::remove_all(dir);
}

TEST(HostileFiles, ReproduceWithPolygonFilesOneNamedP1) {
  // A file called P1.json with other vertices than the thesis's P1, and a rectangle: chapter 4
  // (whose tables are of P1-P4) builds nothing and says so; no conclusion without data "holds",
  // and the thesis's claims about P1-P4's order are not applicable; the file named P1 is labelled
  // by its path and compared with nothing of the thesis's.
  const auto dir = test::scratch("reproduce_files");
  { std::ofstream(dir / "P1.json") << "[[0,0],[20,0],[19,4],[16,7.5],[11,10],[6,9.5],[2,6]]"; }
  { std::ofstream(dir / "box.json") << "[[0,0],[4,0],[4,2],[0,2]]"; }
  const std::string p1 = (dir / "P1.json").string();
  const auto run = run_regrasp("reproduce --quick --grasps 10 --polygons " + p1 + "," + (dir / "box.json").string() +
                               " --out " + (dir / "out").string());
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string ch3 = test::read_text(dir / "out" / "comparison.md"),
                    ch4 = test::read_text(dir / "out" / "comparison_chapter4.md");
  EXPECT_NE(ch3.find("P1 first: **not applicable**"), std::string::npos) << ch3;
  EXPECT_NE(ch3.find("P1 fewest: **not applicable**"), std::string::npos) << ch3;
  EXPECT_NE(ch3.find(p1 + " d/25"), std::string::npos) << ch3;
  EXPECT_NE(ch4.find("no roadmap was built, and no conclusion is applicable"), std::string::npos) << ch4;
  EXPECT_EQ(ch4.find("**holds**"), std::string::npos) << ch4;
  EXPECT_EQ(ch4.find("**does not hold**"), std::string::npos) << ch4;
  // The thesis's columns of Table 3.2 stay empty for both.
  const std::string t32 = test::read_text(dir / "out" / "table_3_2.md");
  EXPECT_EQ(t32.find("| P1 "), std::string::npos) << t32;
  std::filesystem::remove_all(dir);
}

TEST(HostilePlan, AStartThatIsTheGoal) {
  // --start 15,20,0 --goal 15,20,0 with one grasp: nothing to do, no regrasp (the copy of the
  // start grasp that is the goal grasp used to count as one).
  const auto run = run_regrasp(
      "plan --backend sampled --grasps 20 --nodes 20 --start 15,20,0 --goal 15,20,0 "
      "--start-grasp 0.1,0.3,0.6,0.8 --goal-grasp 0.1,0.3,0.6,0.8");
  ASSERT_EQ(run.status, 0) << run.err;
  const json a = json::parse(run.out);
  EXPECT_TRUE(a["found"].get<bool>());
  EXPECT_EQ(a["regrasps"], 0);
  EXPECT_TRUE(a["steps"].empty()) << a["steps"];
  EXPECT_EQ(a["length"], 0.0);
}

TEST(HostilePlan, AStartTurned1e308Radians) {
  // A direct motion from θ = 10^308 spins 5·10^307 radians: refused on the command line, naming
  // the option; at 10^6 radians (allowed) the animation keeps to 20,000 distance frames — 18 MB,
  // where frame by frame it took 0.9 GB.
  const std::string common =
      "plan --environment open --grasps 10 --nodes 20 --start-grasp 0.03,0.30,0.52,0.74 "
      "--goal 80,20,0 --goal-grasp 0.03,0.30,0.52,0.74 --start 15,20,";
  const auto refused = run_regrasp(common + "1e308");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("--start theta: 1e308 radians is beyond 10^6"), std::string::npos) << refused.err;
  const auto dir = test::scratch("spin");
  const auto spun = run_regrasp(common + "999999 --animate '" + (dir / "a.svg").string() + "'");
  ASSERT_EQ(spun.status, 0) << spun.err;
  EXPECT_GT(json::parse(spun.out)["length"].get<double>(), 999999 / 2.0);
  EXPECT_LT(std::filesystem::file_size(dir / "a.svg"), std::uintmax_t{25} << 20);
  std::filesystem::remove_all(dir);
}

TEST(HostilePlan, ThreeNodesAndNoPath) {
  const auto run = run_regrasp(
      "plan --backend sampled --grasps 20 --nodes 3 --start 15,20,0 --goal 85,20,0 "
      "--start-grasp 0.1,0.3,0.6,0.8 --goal-grasp 0.1,0.3,0.6,0.8");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_FALSE(json::parse(run.out)["found"].get<bool>());
  EXPECT_NE(run.err.find("no path"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("try more --nodes, another --method"), std::string::npos) << run.err;
}

TEST(HostileOutputs, ASymlinkAFifoAndAFileWithItsOwnMode) {
  const auto dir = test::scratch("outputs");
  // A symbolic link stays a link; the file it points to gets the picture.
  { std::ofstream(dir / "real.svg") << "old"; }
  std::filesystem::create_symlink(dir / "real.svg", dir / "link.svg");
  ASSERT_EQ(run_regrasp("draw --out " + (dir / "link.svg").string()).status, 0);
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.svg"));
  EXPECT_EQ(test::read_text(dir / "real.svg").rfind("<svg", 0), 0u);
  // A dangling link: the file is made where it points.
  std::filesystem::create_symlink(dir / "made.svg", dir / "dangling.svg");
  ASSERT_EQ(run_regrasp("draw --out " + (dir / "dangling.svg").string()).status, 0);
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "dangling.svg"));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "made.svg"));
  // A FIFO is written to, not replaced by a file.
  const auto fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto run = run_shell("cat '" + fifo.string() + "' > '" + (dir / "from_pipe").string() +
                             "' & \"$R\" draw --out '" + fifo.string() + "'; wait");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(std::filesystem::status(fifo).type(), std::filesystem::file_type::fifo);
  EXPECT_EQ(test::read_text(dir / "from_pipe").rfind("<svg", 0), 0u);
  // A rewritten file keeps its mode.
  { std::ofstream(dir / "private.svg") << "old"; }
  std::filesystem::permissions(dir / "private.svg",
                               std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  ASSERT_EQ(run_regrasp("draw --out " + (dir / "private.svg").string()).status, 0);
  EXPECT_EQ(std::filesystem::status(dir / "private.svg").permissions(),
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  // Nothing stray.
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  std::filesystem::remove_all(dir);
}

TEST(HostileOutputs, AStudyThatRunsOutOfRoomLeavesTheOldFilesAsTheyWere) {
  // The first run writes the study; the second (another seed) hits a file-size limit of a block
  // or two with its larger files: exit 2, and every file is still the first run's, none half-new, no
  // temporary left.
  const auto dir = test::scratch("study_full");
  const std::string study = "study sampling --polygons P1 --radius-factors 25 --runs 2 --grasps 6 --no-timing --out '" +
                            (dir / "s").string() + "'";
  ASSERT_EQ(run_regrasp(study).status, 0);
  std::map<std::string, std::string> before;
  for (const auto& e : std::filesystem::directory_iterator(dir / "s"))
    before[e.path().filename().string()] = test::read_text(e.path());
  const auto full = run_shell("ulimit -f 2; \"$R\" " + study + " --seed 2 > '" + (dir / "printed").string() + "'");
  EXPECT_EQ(full.status, 2) << full.err;
  EXPECT_NE(full.err.find("cannot write"), std::string::npos) << full.err;
  std::map<std::string, std::string> after;
  for (const auto& e : std::filesystem::directory_iterator(dir / "s"))
    after[e.path().filename().string()] = test::read_text(e.path());
  EXPECT_EQ(after.size(), before.size());
  for (const auto& [name, text] : before) EXPECT_TRUE(after[name] == text) << name << " changed";
  std::filesystem::remove_all(dir);
}

// The files of `dir` by name, with their contents.
std::map<std::string, std::string> files_in(const std::filesystem::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    out[e.path().filename().string()] = test::read_text(e.path());
  return out;
}

TEST(HostileFiles, MergingACollisionShardWithASamplingShard) {
  const auto dir = test::scratch("merge_kinds");
  const std::string d = dir.string();
  ASSERT_EQ(run_regrasp("study sampling --polygons P1 --radius-factors 25 --runs 1 --grasps 4 --no-timing --shard 1/2 "
                        "--out '" +
                        d + "/s'")
                .status,
            0);
  ASSERT_EQ(run_regrasp("study collision --polygons P1 --radius-factors 25 --sds 0.5 --methods Sp --runs 1 --nodes 4 "
                        "--grasps 4 --shard 2/2 --out '" +
                        d + "/c'")
                .status,
            0);
  const auto merged = run_regrasp("study merge '" + d + "/s/study-shard-1-of-2.jsonl' '" + d +
                                  "/c/collision-shard-2-of-2.jsonl' --out '" + d + "/m'");
  EXPECT_EQ(merged.status, 2);
  EXPECT_NE(merged.err.find("is not a sampling-study shard as"), std::string::npos) << merged.err;
  EXPECT_EQ(merged.err.find("unknown key"), std::string::npos) << merged.err;
  std::filesystem::remove_all(dir);
}

TEST(HostileCheckLine, IndicesBeyondTheInt64Range) {
  // 2^64 - 1 as an edge and 2^63 as a stage: too large, said so — not read as -1 or -2^63.
  const json a = answer_between_good_lines(R"({"id":"e","query":"grasp","polygon":"P1","radius":{"factor":25},)"
                                           R"("grasp":[{"edge":18446744073709551615,"lambda":0.5},0.3,0.5,0.7]})");
  EXPECT_EQ(a["error"], "line 2: grasp[0].edge: 18446744073709551615 is too large (expected an integer index)");
  const auto explained = run_regrasp(
      "explain", R"({"query":"regrasp","polygon":"P1","radius":{"factor":25},"method":"sequential","order":[0,1,2,3],)"
                 R"("from":[0.03,0.30,0.52,0.74],"to":[0.05,0.32,0.55,0.76],"t":0.5,"stage":9223372036854775808})"
                 "\n");
  EXPECT_EQ(json::parse(explained.out)["error"],
            "line 1: stage: 9223372036854775808 is too large (expected an integer)");
}

TEST(HostileCheckLine, AFarButEmptyMove) {
  // From (-1e299, -1e299) to (1e299, 1e299) in ±1e300 bounds with nothing in the way: valid,
  // not "degenerate (a tangency?)" — both ends far from the one obstacle and from the bounds.
  const json a = json::parse(
      run_regrasp(
          "check",
          R"({"id":"far","query":"move","polygon":"P1","radius":{"factor":25},"grasp":[0.03,0.30,0.52,0.74],)"
          R"("from":[-1e299,-1e299,0],"to":[1e299,1e299,0],"environment":{"bounds":[[-1e300,-1e300],[1e300,1e300]],)"
          R"("obstacles":[[[0,5e299],[1,5e299],[0,5.0000001e299]]]}})"
          "\n")
          .out);
  EXPECT_EQ(a["verdict"], "valid") << a;
}

TEST(HostileOutputs, AConformanceSuiteThatRunsOutOfRoomLeavesTheOldSuiteWhole) {
  // A second suite whose cases.jsonl (8 kB) fits a 10 kB file-size limit but whose
  // expected.jsonl (13 kB) does not: exit 2, and the three files are still the first suite's —
  // not a new cases.jsonl beside the old expected.jsonl — with no temporary left.
  const auto dir = test::scratch("suite_full");
  const std::string out = (dir / "suite").string();
  ASSERT_EQ(run_regrasp("conformance generate --size 1 --seed 5 --out '" + out + "'").status, 0);
  const auto before = files_in(dir / "suite");
  const auto full =
      run_shell("ulimit -f 10; \"$R\" conformance generate --size 2 --seed 6 --out '" + out + "' > /dev/null");
  EXPECT_EQ(full.status, 2) << full.err;
  EXPECT_NE(full.err.find("cannot write"), std::string::npos) << full.err;
  EXPECT_EQ(files_in(dir / "suite"), before);
  std::filesystem::remove_all(dir);
}

TEST(HostileOutputs, AConformanceOutThatCannotBeMadeIsRefusedBeforeTheWork) {
  const auto dir = test::scratch("suite_out");
  { std::ofstream(dir / "file") << "x"; }
  const auto gen = run_regrasp("conformance generate --size 1 --out '" + (dir / "file" / "suite").string() + "'");
  EXPECT_EQ(gen.status, 2);
  EXPECT_NE(gen.err.find("--out: cannot create"), std::string::npos) << gen.err;
  EXPECT_EQ(gen.out, "");  // refused before the suite was generated
  std::filesystem::remove_all(dir);
}

TEST(HostileOutputs, AScorecardPairWithADeviceSymlinkAmongThem) {
  // scorecard.md a link to /dev/null: a set written whole cannot half-go to a device, so the
  // score is refused before either file is written (scorecard.json is not made).
  const auto dir = test::scratch("score_device");
  const std::string suite = std::string(REGRASP_TEST_DATA) + "/conformance/suite";
  const auto answers = run_regrasp("check " + suite + "/cases.jsonl");
  { std::ofstream(dir / "answers.jsonl") << answers.out; }
  std::filesystem::create_directories(dir / "out");
  std::filesystem::create_symlink("/dev/null", dir / "out" / "scorecard.md");
  const auto score = run_regrasp("conformance score " + suite + " '" + (dir / "answers.jsonl").string() + "' --out '" +
                                 (dir / "out").string() + "'");
  EXPECT_EQ(score.status, 2);
  EXPECT_NE(score.err.find("not a regular file"), std::string::npos) << score.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "scorecard.json"));
  // Answers from a standard input that is a directory: an error, not every case missing.
  const auto from_dir = run_shell("\"$R\" conformance score " + suite + " - --out '" + (dir / "out2").string() +
                                  "' < '" + dir.string() + "' > /dev/null");
  EXPECT_EQ(from_dir.status, 2);
  EXPECT_NE(from_dir.err.find("the standard input: it is a directory"), std::string::npos) << from_dir.err;
  std::filesystem::remove_all(dir);
}

TEST(HostileOutputs, AnUnusableOutIsRefusedBeforeTheWork) {
  const auto dir = test::scratch("bad_out");
  { std::ofstream(dir / "file") << "x"; }
  const std::string under_a_file = (dir / "file" / "sub").string();
  for (const std::string& args :
       {"study sampling --runs 1 --grasps 4 --out " + under_a_file, "reproduce --quick --out " + under_a_file,
        "draw --out " + (dir / "no" / "such" / "x.svg").string(),
        "graph --grasps 4 --edges " + (dir / "no" / "e.csv").string(),
        "plan --start 15,20,0 --goal 85,20,0 --start-grasp 0.1,0.3,0.6,0.8 --goal-grasp 0.1,0.3,0.6,0.8 --svg " +
            (dir / "no" / "p.svg").string()}) {
    const auto run = run_regrasp(args);
    EXPECT_EQ(run.status, 2) << args << "\n" << run.err;
    EXPECT_TRUE(run.err.find("cannot create") != std::string::npos ||
                run.err.find("is not a directory") != std::string::npos)
        << args << "\n"
        << run.err;
    EXPECT_TRUE(run.out.empty()) << args << ": the work ran\n" << run.out;
  }
  std::filesystem::remove_all(dir);
}

TEST(HostileFiles, AnEnvironmentFileWithTheTypoObstacle) {
  const auto dir = test::scratch("typo");
  {
    std::ofstream(dir / "env.json")
        << R"({"bounds": [[0, 0], [100, 100]], "obstacle": [[[10, 10], [90, 10], [50, 90]]]})";
  }
  { std::ofstream(dir / "poly.json") << R"({"vertice": [[0, 0], [1, 0], [0, 1]]})"; }
  const auto env =
      run_regrasp("draw --environment " + (dir / "env.json").string() + " --out " + (dir / "x.svg").string());
  EXPECT_EQ(env.status, 1);
  EXPECT_NE(env.err.find("unknown key \"obstacle\""), std::string::npos) << env.err;
  const auto poly =
      run_regrasp("draw --polygon " + (dir / "poly.json").string() + " --out " + (dir / "x.svg").string());
  EXPECT_EQ(poly.status, 1);
  EXPECT_NE(poly.err.find("unknown key \"vertice\""), std::string::npos) << poly.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.svg"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace regrasp
