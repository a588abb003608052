// Numbers and comma lists in the commands' option values ("--threads 2", "--rounds 32,128",
// "--keep 0.99"): the whole text must be the number, so "3x", " 3", "" and "1,,2" are refused
// instead of read as far as they go, and an option can name the value it could not use.
// Part of ubd_cli_common: the runtime command `ubd` and the offline `ubd-offline` share it.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace ubd::cli {

// A finite decimal number (strtod's forms, "nan" and "inf" refused) within [lo, hi].
bool parse_double(const std::string& text, double* out, double lo = -std::numeric_limits<double>::max(),
                  double hi = std::numeric_limits<double>::max());

// A base-10 integer within [lo, hi] (by default: what an int holds; larger is refused, not wrapped).
bool parse_int(const std::string& text, int* out, int lo = std::numeric_limits<int>::min(),
               int hi = std::numeric_limits<int>::max());

// Comma-separated items, each as above and within [lo, hi]. False (and *out cleared) when the
// list is empty, an item is empty (",1", "1,,2", "1,") or an item does not read.
bool parse_double_list(const std::string& text, std::vector<double>* out,
                       double lo = -std::numeric_limits<double>::max(), double hi = std::numeric_limits<double>::max());
bool parse_int_list(const std::string& text, std::vector<int>* out, int lo = std::numeric_limits<int>::min(),
                    int hi = std::numeric_limits<int>::max());
// Comma-separated names ("--mixes inria,tud"), each kept as given. False (and *out cleared) when
// the list or an item is empty: "a,,b" and "a," are slips, not a request for an unnamed item.
bool parse_name_list(const std::string& text, std::vector<std::string>* out);

}  // namespace ubd::cli
