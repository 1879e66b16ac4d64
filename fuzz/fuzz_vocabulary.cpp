// libFuzzer target: place-recognition vocabulary files (df::vocabulary_from_bytes, both kinds).
// Bad input may only raise df::InputError; anything else escaping (or a sanitizer report) is a bug.
// Random bytes almost never pass the checksum, so an input whose first byte is 't' or 'h' has the
// rest packed as a tree or hash payload with a valid header, which reaches the payload parsers.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.h"
#include "place/vocabulary.h"
#include "place/vocabulary_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  std::string bytes(in);
  if (!in.empty() && (in[0] == 't' || in[0] == 'h'))
    bytes = df::pack_vocabulary_file(in[0] == 't' ? df::VocabularyKind::kTree : df::VocabularyKind::kHash, in.substr(1));
  try {
    const auto v = df::vocabulary_from_bytes(bytes, "vocabulary.bin");
    // What loads must also quantise and write back the same bytes.
    df::Descriptors d(v->descriptor_bytes());
    d.resize(2);
    (void)v->transform(d, 2);
    if (v->to_file_bytes() != bytes) __builtin_trap();
  } catch (const df::InputError&) {
  }
  return 0;
}
