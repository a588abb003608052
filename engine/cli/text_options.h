// Options that take one text value and keep it as given ("--model PATH"): a command lists them
// in one table, and its parser handles them all in one branch instead of one branch each.
#pragma once

#include <cstddef>
#include <string>

namespace ubd::cli {

struct TextOption {
  const char* name;    // "--model"
  std::string* value;  // where the value goes
};

// The slot option `name` writes to, or nullptr when the table has no such option.
template <std::size_t N>
std::string* text_option_slot(const TextOption (&table)[N], const std::string& name) {
  for (const TextOption& o : table)
    if (name == o.name) return o.value;
  return nullptr;
}

}  // namespace ubd::cli
