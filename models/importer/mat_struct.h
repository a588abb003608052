// Small read-only accessors over libmatio variables: numeric arrays of any class as double,
// strings, struct fields by dotted path. Errors come back as false plus a message naming
// the field, so an importer can say exactly which part of a .mat file it could not use.
#pragma once

#include <matio.h>

#include <string>
#include <vector>

namespace ubd::mat {

// An opened MAT file and one variable read from it (owns both).
class MatFile {
 public:
  MatFile() = default;
  ~MatFile();
  MatFile(const MatFile&) = delete;
  MatFile& operator=(const MatFile&) = delete;

  bool open(const std::string& path, const char* variable, std::string* error);
  const matvar_t* root() const { return var_; }

 private:
  mat_t* file_ = nullptr;
  matvar_t* var_ = nullptr;
};

// Field at a dotted path below a 1x1 struct ("opts.pPyramid.nPerOct"); nullptr if absent.
const matvar_t* field(const matvar_t* root, const std::string& dotted_path);
std::size_t element_count(const matvar_t* v);
// Every element of a real numeric array, converted to double (column-major order).
bool numbers(const matvar_t* v, std::vector<double>* out);
// A char array as a std::string (ASCII).
bool text(const matvar_t* v, std::string* out);

}  // namespace ubd::mat
