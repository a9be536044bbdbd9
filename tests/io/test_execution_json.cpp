#include <catch2/catch.hpp>

#include <algorithm>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <toorad/body/human_model.hpp>
#include <toorad/body/subtask.hpp>
#include <toorad/cloth/sleeve_outcome.hpp>
#include <toorad/control/dressing_run.hpp>
#include <toorad/control/executor.hpp>
#include <toorad/control/fault_plan.hpp>
#include <toorad/control/hardware_interface.hpp>
#include <toorad/control/mock_sleeve.hpp>
#include <toorad/control/plan_execution.hpp>
#include <toorad/io/execution_json.hpp>

#include "support/invalid_argument.hpp"

using namespace toorad;
using toorad::test::invalid_argument_message;

TEST_CASE("io: a fault file reads into a fault plan", "[io]") {
  const FaultPlan p = parse_fault_plan(R"({"toorad_faults": 1, "faults": [
      {"kind": "ft_spike", "start_s": 4.0, "end_s": 4.2, "magnitude": 30},
      {"kind": "emergency_stop", "start_s": 9}]})");
  REQUIRE(p.size() == 2);
  CHECK(p[0].kind == FaultKind::FtSpike);
  CHECK(p[0].start_s == 4.0);
  CHECK(p[0].end_s == 4.2);
  CHECK(p[0].magnitude == 30);
  CHECK(p[1].kind == FaultKind::EmergencyStop);
  CHECK(std::isinf(p[1].end_s));
  CHECK(p[1].magnitude == 0);
  CHECK(parse_fault_plan(R"({"toorad_faults": 1, "faults": []})").empty());
}

TEST_CASE("io: a bad fault file names the field", "[io]") {
  auto message = [](const std::string& text) { return invalid_argument_message([&] { parse_fault_plan(text); }); };
  CHECK(message("{").find("faults: not valid JSON") != std::string::npos);
  CHECK(message(R"({"toorad_faults": 2, "faults": []})").find("faults: toorad_faults: only format 1") !=
        std::string::npos);
  CHECK(message(R"({"toorad_faults": 1})").find("faults: faults: missing") != std::string::npos);
  CHECK(message(R"({"toorad_faults": 1, "faults": [{"kind": "gremlins", "start_s": 1}]})")
            .find("faults[0].kind: fault kind 'gremlins' is not known") != std::string::npos);
  CHECK(message(R"({"toorad_faults": 1, "faults": [{"kind": "ft_spike"}]})").find("faults[0].start_s: missing") !=
        std::string::npos);
  CHECK(message(R"({"toorad_faults": 1, "faults": [{"kind": "ft_spike", "start_s": "soon"}]})")
            .find("faults[0].start_s: expected a number, got string") != std::string::npos);
  CHECK(message(R"({"toorad_faults": 1, "faults": [{"kind": "jitter", "start_s": 0, "magnitude": 0.5}]})")
            .find("faults[0]: fault jitter.magnitude = 0.5") != std::string::npos);
  CHECK(message(R"({"toorad_faults": 1, "faults": [{"kind": "ft_dropout", "start_s": 3, "end_s": 1}]})")
            .find("end_s = 1: must be > start_s = 3") != std::string::npos);
  CHECK(message(R"({"toorad_faults": 1, "faults": [], "fault": []})").find("faults: fault: unknown key") !=
        std::string::npos);
  CHECK(message(R"({"toorad_faults": 1, "faults": [{"kind": "ft_spike", "start_s": 1, "magnitud": 40}]})")
            .find("faults[0].magnitud: unknown key") != std::string::npos);
  std::string many = R"({"toorad_faults": 1, "faults": [)";
  for (int i = 0; i < 33; ++i) many += std::string(i ? "," : "") + R"({"kind": "emergency_stop", "start_s": 1})";
  CHECK(message(many + "]}").find("has 33 elements, expected 0 to 32") != std::string::npos);
  CHECK(invalid_argument_message([] { load_fault_plan("/nonexistent/faults.json"); }).find("cannot open") !=
        std::string::npos);
}

TEST_CASE("io: the execution report sums the subtasks", "[io]") {
  SubtaskResult a;
  a.success = true;
  a.status = ExecutorStatus::Completed;
  a.duration_s = 10;
  a.trigger_s = 1.5;
  a.peak_force_n = 3;
  a.min_distance_m = 0.04;
  a.max_distance_m = 0.06;
  SubtaskResult b = a;
  b.success = false;
  b.status = ExecutorStatus::ForceLimit;
  b.duration_s = 4;
  b.peak_force_n = 16;
  b.max_consecutive_ticks_over_limit = 1;
  b.min_distance_m = 0.03;
  b.trigger_s = kNaN;
  const std::vector<ExecutedSubtask> runs = {{{Side::Left, SubtaskKind::WholeArm}, a, std::nullopt},
                                             {{Side::Right, SubtaskKind::WholeArm}, b, std::nullopt}};
  const nlohmann::ordered_json j = write_execution_report(summarize_execution(runs), {"50th-percentile", "tremor", 7});
  CHECK(j["toorad_execution"] == 1);
  CHECK(j["success"] == false);
  CHECK(j["stop_reason"] == "force_limit");
  CHECK(j["duration_s"] == 14.0);
  CHECK(j["peak_force_n"] == 16.0);
  CHECK(j["max_consecutive_ticks_over_limit"] == 1);
  CHECK(j["min_distance_m"] == 0.03);
  CHECK(j["max_distance_m"] == 0.06);
  REQUIRE(j["subtasks"].size() == 2);
  CHECK(j["subtasks"][0]["name"] == "left_all");
  CHECK(j["subtasks"][0]["success"] == true);
  CHECK(j["subtasks"][1]["trigger_s"].is_null());
  CHECK(write_execution_report(summarize_execution({runs[0]}), {})["stop_reason"] == "completed");
  const nlohmann::ordered_json none = write_execution_report(summarize_execution({}), {});
  CHECK(none["success"] == false);
  CHECK(none["stop_reason"] == "no_subtasks");
  CHECK(none["min_distance_m"].is_null());
  CHECK_FALSE(j.contains("arms_dressed"));
  CHECK_FALSE(j["subtasks"][0].contains("cloth"));
  CHECK(j["subtasks"][0]["recoveries"].empty());
}

TEST_CASE("io: the report lists every recovery from an IK failure", "[io]") {
  SubtaskResult r;
  r.success = true;
  r.status = ExecutorStatus::Completed;
  r.recoveries = {{8.2, 9, RecoveryKind::IkSolution, 0.61, 0},
                  {11.5, 12, RecoveryKind::Replan, 0.96, 8},
                  {12.0, 13, RecoveryKind::None, 0, 0}};
  const nlohmann::ordered_json j = write_execution_report(
      summarize_execution({{{Side::Left, SubtaskKind::WholeArm}, r, std::nullopt}}), {"p", "step", 11});
  const nlohmann::ordered_json& list = j["subtasks"][0]["recoveries"];
  REQUIRE(list.size() == 3);
  CHECK(list[0]["t_s"] == 8.2);
  CHECK(list[0]["goal"] == 9);
  CHECK(list[0]["recovered_by"] == "ik_solution");
  CHECK(list[0]["joint_change_rad"] == 0.61);
  CHECK(list[1]["recovered_by"] == "replan");
  CHECK(list[1]["replanned_goals"] == 8);
  CHECK(list[2]["recovered_by"] == "none");
}

TEST_CASE("io: with the cloth in the loop the report says each sleeve's verdict and the arms dressed", "[io][cloth]") {
  SubtaskResult done;
  done.success = true;
  done.status = ExecutorStatus::Completed;
  MockSleeveState dressed, caught;
  dressed.verdict.outcome = SleeveOutcome::Success;
  dressed.verdict.passed_hand = dressed.verdict.encircled_at_hand = dressed.verdict.reached_goal = true;
  dressed.verdict.final_rim_progress = 0.61;
  caught.verdict.outcome = SleeveOutcome::Caught;
  caught.verdict.peak_tool_force = 16;
  // The left arm in two subtasks, both dressed; the right arm's sleeve caught.
  const std::vector<ExecutedSubtask> runs = {{{Side::Left, SubtaskKind::Forearm}, done, dressed},
                                             {{Side::Left, SubtaskKind::UpperArm}, done, dressed},
                                             {{Side::Right, SubtaskKind::WholeArm}, done, caught}};
  const nlohmann::ordered_json j = write_execution_report(summarize_execution(runs), {"p", "still", 1});
  CHECK(j["arms"] == 2);
  CHECK(j["arms_dressed"] == 1);
  CHECK(j["subtasks"][0]["cloth"]["outcome"] == "success");
  CHECK(j["subtasks"][0]["cloth"]["final_rim_progress_m"] == 0.61);
  CHECK(j["subtasks"][2]["cloth"]["outcome"] == "caught");
  CHECK(j["subtasks"][2]["cloth"]["peak_tool_force_n"] == 16.0);
  CHECK(j["subtasks"][2]["cloth"]["reached_goal"] == false);
  // One subtask without the cloth: no count of dressed arms at all.
  std::vector<ExecutedSubtask> mixed = runs;
  mixed[1].cloth.reset();
  CHECK_FALSE(write_execution_report(summarize_execution(mixed), {}).contains("arms_dressed"));
}

TEST_CASE("io: the trace CSV has one row per tick under its header", "[io]") {
  std::vector<TickRecord> trace(3);
  trace[1].t_s = 0.05;
  trace[1].capacitive_valid = true;
  trace[1].capacitive_m = 0.05;
  trace[2].nearest = "left_armrest";
  trace[2].phase = ExecutorPhase::Reconfiguring;
  std::ostringstream out;
  write_trace_csv(out, {Side::Right, SubtaskKind::Forearm}, trace);
  const std::string text = out.str();
  CHECK(std::count(text.begin(), text.end(), '\n') == 3);
  std::istringstream lines(text);
  std::string line;
  const std::string header = kTraceCsvHeader;
  const auto columns = std::count(header.begin(), header.end(), ',');
  while (std::getline(lines, line)) {
    CHECK(std::count(line.begin(), line.end(), ',') == columns);
    CHECK(line.rfind("right_forearm,", 0) == 0);
  }
  CHECK(text.find(",0.05,") != std::string::npos);
  CHECK(text.find(",reconfiguring,") != std::string::npos);
  CHECK(text.substr(text.size() - 14) == ",left_armrest\n");
}
