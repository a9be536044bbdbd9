// libFuzzer target for the profile parser: any input must either parse into a profile or be
// rejected with toorad::InvalidArgument — never crash, hang, leak or trip a sanitizer.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <toorad/io/profile_json.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const toorad::Profile p = toorad::parse_profile(std::string_view(reinterpret_cast<const char*>(data), size));
    // A parsed profile must write and re-read to the same canonical form.
    const auto canonical = toorad::write_profile(p);
    if (toorad::write_profile(toorad::parse_profile(canonical.dump())) != canonical) __builtin_trap();
  } catch (const toorad::InvalidArgument&) {}
  return 0;
}
