// io.read_csv's parser (plugins/io/csv.cpp): header with units, number cells in maic's one
// syntax, strings, write_csv's inf/nan. Any bytes: a table or a maic::Error. A table read must
// write back and read again to the same text (the round trip io.write_csv promises; compared as
// text so that a NaN cell equals itself).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "csv.hpp"
#include "maic/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  maic::Table table;
  try {
    table = maic::io::read_csv_text(text, "fuzz.csv");
  } catch (const maic::Error&) {
    return 0;
  }
  const std::string again = maic::io::write_csv_text(table);
  try {
    if (maic::io::write_csv_text(maic::io::read_csv_text(again, "again.csv")) != again)
      std::abort();
  } catch (const maic::Error&) {
    std::abort();  // maic wrote a file it cannot read back
  }
  return 0;
}
