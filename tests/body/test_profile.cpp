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
