// libFuzzer target for the feasibility-dataset reader: any input must either parse (whole, or with
// a partial last line allowed) into a dataset whose canonical text reads back to itself, or be
// rejected with toorad::InvalidArgument — never crash, hang, leak or trip a sanitizer.
#include <cstddef>
#include <cstdint>
#include <string>

#include <toorad/io/feasibility_dataset.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (bool partial : {false, true}) {
    try {
      std::size_t complete = 0;
      const toorad::FeasibilityDataset d = toorad::parse_feasibility_dataset(text, "dataset", partial, &complete);
      if (complete > text.size()) __builtin_trap();
      const std::string canonical = toorad::feasibility_dataset_text(d);
      if (toorad::feasibility_dataset_text(toorad::parse_feasibility_dataset(canonical)) != canonical) __builtin_trap();
    } catch (const toorad::InvalidArgument&) {}
  }
  return 0;
}
