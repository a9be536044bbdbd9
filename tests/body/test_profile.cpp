#include <catch2/catch.hpp>

#include <vector>

#include <toorad/body/profile.hpp>
#include <toorad/body/subtask.hpp>

using namespace toorad;

TEST_CASE("body: the alternating sequences are valid and interleave the arms", "[body]") {
  const std::vector<Side> both = {Side::Right, Side::Left};
  const auto sequences = alternating_subtask_sequences(both);
  REQUIRE(sequences.size() == 3);
  for (const auto& sequence : sequences) {
    CHECK(subtask_sequence_error(sequence, both).empty());
    CHECK(sequence[0] == Subtask{Side::Right, SubtaskKind::Forearm});  // the first arm of `dress` first
    CHECK(sequence[1].side == Side::Left);
    CHECK(sequence.back().side != sequence[sequence.size() - 2].side);  // neither arm's two parts adjacent
  }
  CHECK(alternating_subtask_sequences({Side::Left}).empty());
}

TEST_CASE("body: the assisted sequences hold every way of holding the forearms out", "[body]") {
  const std::vector<Side> both = {Side::Left, Side::Right};
  const auto profile = default_subtask_sequences(both);  // whole arms; split arms
  CHECK(assisted_sequences(profile, AssistanceChoice::Pull) == profile);
  const auto held = assisted_sequences(profile, AssistanceChoice::HoldOut);
  REQUIRE(held.size() == 1);  // the whole-arm sequence has no forearm to hold out
  CHECK(to_string(held[0][0]) == "left_forearm_held");
  CHECK(to_string(held[0][2]) == "right_forearm_held");
  CHECK(held[0][1].assistance == Assistance::Pull);  // the upper arms are pulled
  const auto either = assisted_sequences(profile, AssistanceChoice::Either);
  REQUIRE(either.size() == 5);  // the two, then left held, right held, both held
  CHECK(either[0] == profile[0]);
  CHECK(either[1] == profile[1]);
  CHECK(either[2][0].assistance == Assistance::HoldOut);
  CHECK(either[2][2].assistance == Assistance::Pull);
  CHECK(either[3][0].assistance == Assistance::Pull);
  CHECK(either[3][2].assistance == Assistance::HoldOut);
  CHECK(either[4] == held[0]);
  for (const auto& sequence : either) CHECK(subtask_sequence_error(sequence, both).empty());
  CHECK(assisted_sequences(either, AssistanceChoice::Either) == either);  // nothing added twice
  CHECK(parse_subtask("right_forearm_held") == Subtask{Side::Right, SubtaskKind::Forearm, Assistance::HoldOut});
  CHECK_FALSE(parse_subtask("right_upper_arm_held").has_value());
  CHECK_FALSE(parse_subtask("_held").has_value());
  CHECK(parse_assistance_choice("either") == AssistanceChoice::Either);
  CHECK_FALSE(parse_assistance_choice("both").has_value());
}
