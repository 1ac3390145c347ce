// Safe files and honest runs, end to end through the binary: -o writes FIFOs and devices through
// and never over the domain, two evolve runs cannot share a directory nor overwrite a finished
// run, --resume refuses contradicting flags, inputs are read only up to a cap, NaN and 1e23 fail
// the range checks, and an interrupted run claims only the results it has.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/cli/run_cli.hpp"

namespace btforge {
namespace {

namespace fs = std::filesystem;
using testing::read_all;
using testing::run_cli;
using testing::run_shell;

std::string fresh_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "btforge_safety_" + name + "_" + std::to_string(::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const std::string kBinary = BTFORGE_BINARY;

// A shell script of several commands, in the source tree, with its output captured (run_shell's
// "cd && " and redirections would otherwise bind to its first and last command only).
testing::CliResult script(const std::string& commands) { return run_shell("true; { " + commands + "; }"); }

// ----- output paths ----------------------------------------------------------------------------

TEST(SafeOutput, AFifoIsWrittenThroughAndStaysAFifo) {
  const std::string dir = fresh_dir("fifo");
  ASSERT_EQ(::mkfifo((dir + "/pipe").c_str(), 0600), 0);
  const auto r = script("cat " + dir + "/pipe > " + dir + "/received & " + kBinary +
                        " plan domains/tower3.yaml --format genome -o " + dir + "/pipe; code=$?; wait; exit $code");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_fifo(dir + "/pipe"));
  const auto expected = run_cli("plan domains/tower3.yaml --format genome");
  ASSERT_EQ(expected.exit_code, 0);
  EXPECT_EQ(read_all(dir + "/received"), expected.out);
  fs::remove_all(dir);
}

TEST(SafeOutput, ADirectoryIsRefusedWithExit2) {
  const std::string dir = fresh_dir("dir");
  const auto r = run_cli("plan domains/tower3.yaml --format genome -o " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir + " is a directory"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_directory(dir));
  fs::remove_all(dir);
}

TEST(SafeOutput, DashIsStandardOutput) {
  const auto r = run_cli("plan domains/tower3.yaml --format genome -o -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, run_cli("plan domains/tower3.yaml --format genome").out);
  EXPECT_FALSE(r.out.empty());
  EXPECT_FALSE(fs::exists(std::string(BTFORGE_SOURCE_DIR) + "/-"));
  const auto png = run_cli("plan domains/tower3.yaml --format png -o -");
  ASSERT_EQ(png.exit_code, 0) << png.err;
  EXPECT_EQ(png.out.substr(1, 3), "PNG");
}

TEST(SafeOutput, TheRunsOwnInputsAreNeverOverwritten) {
  const std::string dir = fresh_dir("inputs");
  fs::copy_file(std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml", dir + "/tower3.yaml");
  const std::string domain = read_all(dir + "/tower3.yaml");
  auto r = run_cli("plan " + dir + "/tower3.yaml --format genome -o " + dir + "/tower3.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is an input of this run"), std::string::npos) << r.err;
  ASSERT_EQ(run_cli("plan " + dir + "/tower3.yaml --format genome -o " + dir + "/tree.genome").exit_code, 0);
  const std::string tree = read_all(dir + "/tree.genome");
  r = run_cli("show " + dir + "/tower3.yaml --tree " + dir + "/tree.genome --format xml -o " + dir + "/tree.genome");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = run_cli("run " + dir + "/tower3.yaml --trace " + dir + "/tower3.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  fs::create_symlink("tower3.yaml", dir + "/link.jsonl");
  r = run_cli("run " + dir + "/tower3.yaml --trace " + dir + "/link.jsonl");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(read_all(dir + "/tower3.yaml"), domain);
  EXPECT_EQ(read_all(dir + "/tree.genome"), tree);
  fs::remove_all(dir);
}

TEST(SafeOutput, AnExistingFileKeepsItsPermissionBits) {
  const std::string dir = fresh_dir("mode");
  std::ofstream(dir + "/tree.xml") << "old";
  ::chmod((dir + "/tree.xml").c_str(), 0640);
  ASSERT_EQ(run_cli("plan domains/tower3.yaml --format xml -o " + dir + "/tree.xml").exit_code, 0);
  struct stat st {};
  ASSERT_EQ(::stat((dir + "/tree.xml").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_NE(read_all(dir + "/tree.xml").find("<root"), std::string::npos);
  fs::remove_all(dir);
}

// ----- run directories -------------------------------------------------------------------------

TEST(SafeRunDirectory, ASecondEvolveOnTheSameDirectoryIsRefusedWithTheHoldersPid) {
  const std::string dir = fresh_dir("lock");
  fs::remove_all(dir);
  // The first run lasts until it is stopped; the second starts once the first holds the lock.
  const auto r = script(kBinary + " evolve domains/tower3.yaml --generations 10000000 --out " + dir +
                        " >/dev/null 2>&1 & first=$!; for i in $(seq 100); do [ -s " + dir +
                        "/run.lock ] && break; sleep 0.05; done; " + kBinary +
                        " evolve domains/tower3.yaml --generations 5 --out " + dir +
                        " --force; second=$?; echo pid=$first; "
                        "kill -TERM $first; wait $first; echo first=$?; exit $second");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string pid =
      r.out.substr(r.out.find("pid=") + 4, r.out.find('\n', r.out.find("pid=")) - r.out.find("pid=") - 4);
  EXPECT_NE(r.err.find(dir + " is in use by another btforge process (pid " + pid + ")"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("first=130"), std::string::npos) << r.out;  // SIGTERM: exit 130
  fs::remove_all(dir);
}

TEST(SafeRunDirectory, AnExistingRunIsNotOverwrittenWithoutResumeOrForce) {
  const std::string dir = fresh_dir("existing");
  ASSERT_EQ(run_cli("evolve domains/tower3.yaml --generations 3 --seed 1 --out " + dir).exit_code, 0);
  const std::string before = read_all(dir + "/checkpoint.json");
  auto r = run_cli("evolve domains/tower3.yaml --generations 3 --seed 2 --out " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir + " holds a run already"), std::string::npos) << r.err;
  EXPECT_EQ(read_all(dir + "/checkpoint.json"), before);
  EXPECT_EQ(run_cli("evolve domains/tower3.yaml --resume " + dir + " --generations 4").exit_code, 0);
  r = run_cli("evolve domains/tower3.yaml --generations 3 --seed 2 --force --json --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(read_all(dir + "/checkpoint.json"))["config"]["seed"], 2);
  fs::remove_all(dir);
}

TEST(SafeRunDirectory, EveryContradictingResumeFlagIsRefused) {
  const std::string dir = fresh_dir("contradict");
  ASSERT_EQ(run_cli("evolve domains/tower3.yaml --generations 4 --seed 3 --population 12 --out " + dir).exit_code, 0);
  const std::string before = read_all(dir + "/checkpoint.json");
  const std::pair<const char*, const char*> cases[] = {
      {"--seed 4", "--seed 4 contradicts the run in"},
      {"--population 14", "--population 14 contradicts"},
      {"--from random", "--from random contradicts"},
      {"--selection elitist", "--selection elitist contradicts"},
      {"--episodes 3", "--episodes 3 contradicts"},
      {"--keep-baseline", "--keep-baseline on contradicts"},
      {"--objective robust", "--objective robust contradicts"},
      {"--replan", "--replan on contradicts"},
      {"--generations 2", "--generations 2 is below the 4 generation(s)"},
  };
  for (const auto& [flag, message] : cases) {
    const auto r = run_cli("evolve domains/tower3.yaml --resume " + dir + " " + flag);
    EXPECT_EQ(r.exit_code, 2) << flag;
    EXPECT_NE(r.err.find(message), std::string::npos) << flag << ": " << r.err;
  }
  EXPECT_EQ(read_all(dir + "/checkpoint.json"), before);
  // The stored values repeated are fine.
  EXPECT_EQ(
      run_cli("evolve domains/tower3.yaml --resume " + dir + " --seed 3 --population 12 --generations 5").exit_code, 0);
  fs::remove_all(dir);
}

TEST(SafeRunDirectory, ADamagedCheckpointIsExit2NotACrash) {
  const std::string dir = fresh_dir("damaged");
  ASSERT_EQ(run_cli("evolve domains/tower3.yaml --generations 3 --out " + dir).exit_code, 0);
  auto j = nlohmann::json::parse(read_all(dir + "/checkpoint.json"));
  j["population"] = nlohmann::json::array();
  std::ofstream(dir + "/checkpoint.json") << j.dump();
  const auto r = run_cli("evolve domains/tower3.yaml --resume " + dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("checkpoint damaged"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// ----- signals and honest output ---------------------------------------------------------------

// Starts `args`, sends `signal` after `delay` seconds and reports the exit code. A command still
// running 60 s after the signal is killed (exit code 137): a guard against a hang, not a speed
// target (how soon a command stops is a promise of docs/commands.md "Files and safety", not a
// figure tests measure).
struct Stopped {
  int exit_code = -1;
  std::string out, err;
};
Stopped stop_after(const std::string& args, const char* signal, double delay) {
  const auto r = script(kBinary + " " + args + " & p=$!; sleep " + std::to_string(delay) + "; kill -" + signal +
                        " $p; (sleep 60; kill -KILL $p 2>/dev/null) & g=$!; wait $p; c=$?; kill $g 2>/dev/null; "
                        "echo \"code=$c\" >&2");
  Stopped s;
  const auto at = r.err.rfind("code=");
  s.exit_code = std::stoi(r.err.substr(at + 5));
  s.out = r.out;
  s.err = r.err.substr(0, at);
  return s;
}

// Neither command could end on its own in the time (10^9 episodes, 10^7 generations), so exit
// code 130 says that the signal ended it, and ended it cleanly.
TEST(SafeSignals, EveryCommandStopsOnASignalWithExit130) {
  const auto run = stop_after("run domains/tower3.yaml --episodes 1000000000", "INT", 0.5);
  EXPECT_EQ(run.exit_code, 130);
  const auto evolve = stop_after("evolve domains/tower3.yaml --generations 10000000", "TERM", 1.0);
  EXPECT_EQ(evolve.exit_code, 130);
}

TEST(SafeSignals, GenerationZeroOfALargePopulationStopsOnASignalAndClaimsNothing) {
  const std::string dir = fresh_dir("gen0");
  fs::remove_all(dir);
  const auto s = stop_after("evolve domains/tower3.yaml --population 100000 --generations 1 --out " + dir, "INT", 0.5);
  EXPECT_EQ(s.exit_code, 130);
  EXPECT_NE(s.err.find("interrupted before generation 0 was complete; nothing was written"), std::string::npos)
      << s.err;
  EXPECT_EQ(s.out.find("best fitness"), std::string::npos) << s.out;
  EXPECT_EQ(s.out.find("written to"), std::string::npos) << s.out;
  EXPECT_FALSE(fs::exists(dir + "/checkpoint.json"));
  fs::remove_all(dir);
}

// Ctrl-C during the first episode (a physics episode of a tree that puts a brick back as soon as
// it picks it, 10^9 ticks allowed) stops it before its end, where the recordings are written: run
// says that none was, on stderr and in --json's notes, rather than leaving the user to find the
// files missing.
TEST(SafeSignals, AFirstEpisodeStoppedByASignalSaysNoRecordingWasWritten) {
#ifndef BTFORGE_HAS_PHYSICS
  GTEST_SKIP() << "needs the physics world: a symbolic episode ends before a signal can stop it";
#endif
  const std::string dir = fresh_dir("record_signal");
  const std::string record = dir + "/first.html", trace = dir + "/first.jsonl";
  const auto note = [](const std::string& file) {
    return "the first episode was interrupted before it ended: no recording was written to " + file;
  };
  for (const bool json : {false, true}) {
    const auto s = stop_after(
        "run domains/tower3.yaml --world physics --genome 'f( s( hand_empty pick(red,table) ) "
        "place_on_table(red,table) )' --max-ticks 1000000000 --record " +
            record + " --trace " + trace + (json ? " --json" : ""),
        "INT", 2.0);
    EXPECT_EQ(s.exit_code, 130) << s.err;
    EXPECT_NE(s.err.find("btforge run: note: " + note(record) + "\n"), std::string::npos) << s.err;
    EXPECT_NE(s.err.find("btforge run: note: " + note(trace) + "\n"), std::string::npos) << s.err;
    EXPECT_FALSE(fs::exists(record));
    EXPECT_FALSE(fs::exists(trace));
    if (json) {
      const nlohmann::json j = nlohmann::json::parse(s.out, nullptr, false);
      ASSERT_TRUE(j.is_object()) << s.out;
      EXPECT_EQ(j["interrupted"], true);
      EXPECT_EQ(j["notes"], nlohmann::json::array({note(record), note(trace)})) << s.out;
    }
  }
  // A first episode that ended wrote its files: no note.
  const auto done = run_cli("run domains/tower3.yaml --episodes 1 --record " + record + " --json");
  ASSERT_EQ(done.exit_code, 0) << done.err;
  EXPECT_TRUE(fs::exists(record));
  EXPECT_TRUE(nlohmann::json::parse(done.out)["notes"].empty()) << done.out;
  fs::remove_all(dir);
}

// 400 blocks in one tower to reverse, written in `dir`: planning takes far longer than a
// signal's delay. The domain and problem arguments.
std::string tower_task(const std::string& dir) {
  std::ofstream problem(dir + "/p.pddl");
  problem << "(define (problem big) (:domain blocksworld) (:objects";
  for (int i = 0; i < 400; ++i) problem << " b" << i;
  problem << ") (:init (handempty) (ontable b0) (clear b399)";
  for (int i = 1; i < 400; ++i) problem << " (on b" << i << " b" << i - 1 << ")";
  problem << ") (:goal (and (ontable b399)";
  for (int i = 0; i < 399; ++i) problem << " (on b" << i << " b" << i + 1 << ")";
  problem << ")))\n";
  problem.close();
  return "domains/pddl/blocksworld-domain.pddl " + dir + "/p.pddl";
}

// A signal while planning (where no stop flag is polled: the process ends at once) still
// answers: the interrupted object with --json, a note on stderr without it.
TEST(SafeSignals, ASignalWhilePlanningGivesTheInterruptedAnswer) {
  const std::string dir = fresh_dir("plan_signal");
  const std::string task = tower_task(dir);
  for (const std::string command : {"plan", "run"}) {
    const auto json = stop_after(command + " " + task + " --json", "INT", 1.0);
    EXPECT_EQ(json.exit_code, 130) << command;
    const nlohmann::json j = nlohmann::json::parse(json.out, nullptr, false);
    ASSERT_TRUE(j.is_object()) << command << ": " << json.out;
    EXPECT_EQ(j["status"], "interrupted");
    EXPECT_EQ(j["exit_code"], 130);
    EXPECT_EQ(j["command"], command);
    const auto text = stop_after(command + " " + task, "TERM", 1.0);
    EXPECT_EQ(text.exit_code, 130) << command;
    EXPECT_NE(text.err.find("btforge " + command + ": interrupted"), std::string::npos) << text.err;
    EXPECT_TRUE(text.out.empty()) << text.out;
  }
}

// On a terminal, where plan draws its progress line, Ctrl-C still ends planning at once with
// 130, and the note starts a line of its own rather than trail the progress line.
TEST(SafeSignals, CtrlCWhilePlanningOnATerminalStopsAtOnce) {
  if (run_shell("command -v script").exit_code != 0) GTEST_SKIP() << "no script(1) here";
  const std::string dir = fresh_dir("plan_tty_signal");
  const std::string task = tower_task(dir);
  // script(1) gives plan a terminal and logs what it shows; the signal comes once the progress
  // line is there (the task is read and grounded by then).
  const auto r = run_shell("script -qfec 'echo $$ >" + dir + "/pid; exec " + kBinary + " plan " + task +
                           " >/dev/null' " + dir + "/log >/dev/null & s=$!; i=0; until grep -qs 'plan: work' " + dir +
                           "/log || [ $i -ge 2400 ]; do sleep 0.05; i=$((i+1)); done; kill -INT $(cat " + dir +
                           "/pid); wait $s; echo code=$?");
  const std::string log = read_all(dir + "/log");
  EXPECT_NE(log.find("plan: work "), std::string::npos) << log;
  EXPECT_NE(log.find("\nbtforge plan: interrupted"), std::string::npos) << log;
  EXPECT_NE(r.out.find("code=130"), std::string::npos) << r.out << log;
  fs::remove_all(dir);
}

// A full disk on standard output is a failure with a message, for every command.
TEST(SafeOutput, AFailedWriteToStandardOutputIsExit1WithAMessage) {
  for (const std::string& args : std::vector<std::string>{
           "check domains/tower3.yaml --json", "plan domains/tower3.yaml --json", "plan domains/tower3.yaml",
           "run domains/tower3.yaml --episodes 2 --json", "show domains/tower3.yaml --format json",
           "convert domains/pddl/logistics-domain.pddl domains/pddl/logistics-problem.pddl",
           "evolve domains/tower3.yaml --generations 1 --json --out " + fresh_dir("full_evolve")}) {
    const auto r = script(kBinary + " " + args + " > /dev/full");
    EXPECT_EQ(r.exit_code, 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find("btforge: error: cannot write standard output: No space left on device"), std::string::npos)
        << args << ": " << r.err;
  }
}

// ----- inputs and flags ------------------------------------------------------------------------

TEST(SafeInputs, EndlessAndHugeInputsStopAtTheCap) {
  auto r = run_cli("check /dev/zero");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/dev/zero: error: cannot read domain file: is larger than the 16 MiB input limit"),
            std::string::npos)
      << r.err;
  r = run_cli("run domains/tower3.yaml --tree /dev/zero");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/dev/zero: error: is larger than the 16 MiB input limit (raise it with --max-input-mb)"),
            std::string::npos)
      << r.err;
  const std::string dir = fresh_dir("huge");
  std::ofstream(dir + "/parens.genome") << std::string(2u << 20, '(');
  r = run_cli("run domains/tower3.yaml --max-input-mb 1 --tree " + dir + "/parens.genome");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("larger than the 1 MiB input limit"), std::string::npos) << r.err;
  r = run_cli("run domains/tower3.yaml --tree " + dir + "/parens.genome");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("parens.genome:1:1: error: genome token 1: unexpected character '('"), std::string::npos)
      << r.err;
  fs::remove_all(dir);
}

TEST(SafeInputs, DirectoriesMultipleDocumentsAndByteOrderMarks) {
  const std::string dir = fresh_dir("inputs17");
  auto r = run_cli("check " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is a directory, not a file"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("empty domain file"), std::string::npos) << r.err;
  std::ofstream(dir + "/two.yaml") << read_all(std::string(BTFORGE_SOURCE_DIR) + "/domains/tower3.yaml")
                                   << "\n---\ndomain: other\n";
  r = run_cli("check " + dir + "/two.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds one YAML document; this is document 2"), std::string::npos) << r.err;
  ASSERT_EQ(run_cli("plan domains/tower3.yaml --format genome -o " + dir + "/t.genome").exit_code, 0);
  std::ofstream(dir + "/bom.genome") << "\xEF\xBB\xBF" << read_all(dir + "/t.genome");
  r = run_cli("run domains/tower3.yaml --tree " + dir + "/bom.genome");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  fs::remove_all(dir);
}

// A domain given as a pipe is read once: judging YAML against PDDL must not consume it ("empty
// domain file"). A named FIFO is refused by name before it is opened, since an open with no writer
// waits for ever (btforge/io/input_file.cpp); process substitution's /dev/fd/N is a pipe and read.
TEST(SafeInputs, ADomainFromAPipeIsReadOnceAndANamedFifoIsRefused) {
  const std::string bin = BTFORGE_BINARY;
  auto r = run_shell("sh -c 'cat domains/tower3.yaml | " + bin + " check /dev/stdin'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("domain 'tower3' is valid"), std::string::npos) << r.out << r.err;
  const std::string pddl = "domains/pddl/";
  r = run_shell("sh -c 'cat " + pddl + "door-domain.pddl | " + bin + " check /dev/stdin " + pddl +
                "door-problem.pddl'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_shell("bash -c '" + bin + " check <(cat domains/tower3.yaml)'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("is valid"), std::string::npos) << r.out << r.err;
  const std::string dir = fresh_dir("fifo_domain");
  ASSERT_EQ(::mkfifo((dir + "/d.yaml").c_str(), 0600), 0);
  r = run_shell("timeout 20 " + bin + " check " + dir + "/d.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.err;  // 124 when the open waited for a writer
  EXPECT_NE(r.err.find("is a named pipe (FIFO), not a regular file"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(SafeFlags, RangeErrorsAreShortAndExit2) {
  const std::pair<const char*, const char*> cases[] = {
      {"run domains/tower3.yaml --episodes 1e23", "--episodes must be a whole number, not '1e23'"},
      {"run domains/tower3.yaml --episodes 0", "--episodes must be at least 1"},
      {"run domains/tower3.yaml --seed -1", "--seed must be a whole number"},
      {"run domains/tower3.yaml --drop nan", "--drop must be a probability from 0 to 1, not 'nan'"},
      {"run domains/tower3.yaml --action-failure NaN", "--action-failure must be a probability"},
      {"evolve domains/tower3.yaml --mpi-timeout nan", "--mpi-timeout must be a positive number of seconds"},
      {"plan domains/tower3.yaml --max-seconds -1", "--max-seconds must be a positive number of seconds"},
      {"plan domains/tower3.yaml --max-seconds nan", "--max-seconds must be a positive number"},
      {"evolve domains/tower3.yaml --population 100001", "--population must be at most 100000"},
      {"run domains/tower3.yaml --max-ticks 99999999999999999999999", "--max-ticks must be at most 1000000000"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(std::string("btforge: error: ") + message), std::string::npos) << args << ": " << r.err;
    EXPECT_LT(r.err.find('\n'), 120u) << "a long message: " << r.err;
  }
}

TEST(SafeFlags, CompareHelpStatesTheGaEpisodesDefaultItUses) {
  const auto r = run_cli("compare --help");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("else 5 in a disturbed world"), std::string::npos) << r.out;
}

// Peak resident memory of btforge run with `args`, measured with wait4 on that process alone (so
// other load on the machine does not count), its standard output discarded. kib is -1 when it did
// not exit 0.
struct Usage {
  long kib = -1;
};
Usage measure(const std::vector<std::string>& args) {
  const pid_t child = ::fork();
  if (child == 0) {
    if (::chdir(BTFORGE_SOURCE_DIR) != 0) ::_exit(126);
    ::freopen("/dev/null", "w", stdout);
    std::vector<char*> argv{const_cast<char*>(kBinary.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(kBinary.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  Usage out;
  if (::wait4(child, &status, 0, &usage) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return out;
  out.kib = usage.ru_maxrss;
  return out;
}

TEST(SafeMemory, RunMemoryDoesNotGrowWithEpisodesWithoutJson) {
  // Without --json no episode's JSON is kept (keeping them all, 1M episodes took 1.9 GB):
  // 300,000 episodes take what 3,000 take (14 MB here).
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's quarantine keeps freed memory resident; the Release suite checks this";
#endif
  const long few =
      measure({"run", "domains/tower3.yaml", "--episodes", "3000", "--action-failure", "0.5", "--until", "status"}).kib;
  const long many =
      measure({"run", "domains/tower3.yaml", "--episodes", "300000", "--action-failure", "0.5", "--until", "status"})
          .kib;
  ASSERT_GT(few, 0);
  ASSERT_GT(many, 0);
  EXPECT_LT(many, few + 10 * 1024) << "KiB: " << few << " for 3000 episodes, " << many << " for 300000";
  const auto r = run_cli("run domains/tower3.yaml --episodes 100 --action-failure 0.5 --until status");
  EXPECT_NE(r.out.find("more episode(s) that did not succeed"), std::string::npos) << r.out;
}

TEST(SafeFlags, GenerationZeroOfTwelveThousandFromThePlannerCompletes) {
  // P = 12000 from the planner exhausts the seed's distinct mutants, so generation 0 must fill the
  // population without 10 P fruitless tries of 100 mutations each (about 1 s of CPU; that figure is
  // bench_ga_tower's (--population 12000 --generations 1 --runs 1); here, that
  // generation 0 of such a population completes and fills it.
  const auto r = run_cli("evolve domains/tower3.yaml --population 12000 --generations 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"evaluations\""), std::string::npos) << r.out;
}

TEST(SafeTrace, ABtlogOfMoreThan65535NodesIsRefused) {
  const std::string dir = fresh_dir("btlog");
  std::string g = "s(";
  for (int i = 0; i < 70000; ++i) g += " hand_empty";
  std::ofstream(dir + "/big.genome") << g << " )\n";
  const auto r = run_cli("run domains/tower3.yaml --tree " + dir + "/big.genome --trace " + dir + "/t.btlog");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("at most 65535 nodes; this tree has 70001"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/t.btlog"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace btforge
