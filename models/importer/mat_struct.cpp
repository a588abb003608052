#include "models/importer/mat_struct.h"

#include <cstdint>
#include <limits>

#include "models/importer/mat_precheck.h"

namespace ubd::mat {

MatFile::~MatFile() {
  if (var_ != nullptr) Mat_VarFree(var_);
  if (file_ != nullptr) Mat_Close(file_);
}

bool MatFile::open(const std::string& path, const char* variable, std::string* error) {
  // matio trusts the dimensions it reads: bound them by the file's own bytes first.
  if (!precheck_mat_file(path, error)) return false;
  file_ = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  if (file_ == nullptr) {
    *error = "cannot open " + path + " as a MAT file";
    return false;
  }
  var_ = Mat_VarRead(file_, variable);
  if (var_ == nullptr) {
    *error = path + ": no variable '" + variable + "'";
    return false;
  }
  return true;
}

std::size_t element_count(const matvar_t* v) {
  if (v == nullptr || v->dims == nullptr) return 0;
  std::size_t n = 1;
  for (int i = 0; i < v->rank; ++i) {
    if (v->dims[i] != 0 && n > std::numeric_limits<std::size_t>::max() / v->dims[i]) return 0;
    n *= v->dims[i];
  }
  return n;
}

const matvar_t* field(const matvar_t* root, const std::string& dotted_path) {
  const matvar_t* v = root;
  std::size_t start = 0;
  while (v != nullptr && start <= dotted_path.size()) {
    const std::size_t dot = dotted_path.find('.', start);
    const std::string name = dotted_path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    // matio leaves data null when it could not allocate the fields: check before asking it.
    if (v->class_type != MAT_C_STRUCT || element_count(v) < 1 || v->data == nullptr ||
        Mat_VarGetNumberOfFields(const_cast<matvar_t*>(v)) == 0 ||
        v->nbytes < element_count(v) * Mat_VarGetNumberOfFields(const_cast<matvar_t*>(v)) * sizeof(matvar_t*))
      return nullptr;
    v = Mat_VarGetStructFieldByName(const_cast<matvar_t*>(v), name.c_str(), 0);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return v;
}

namespace {
template <typename T>
void convert(const void* data, std::size_t n, std::vector<double>* out) {
  const T* p = static_cast<const T*>(data);
  out->assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) (*out)[i] = static_cast<double>(p[i]);
}
}  // namespace

bool numbers(const matvar_t* v, std::vector<double>* out) {
  out->clear();
  if (v == nullptr || v->isComplex) return false;
  const std::size_t n = element_count(v);
  if (n == 0) return true;
  if (v->data == nullptr || v->data_size <= 0 || v->nbytes / static_cast<std::size_t>(v->data_size) < n) return false;
  switch (v->class_type) {
    case MAT_C_DOUBLE: convert<double>(v->data, n, out); return true;
    case MAT_C_SINGLE: convert<float>(v->data, n, out); return true;
    case MAT_C_INT8: convert<std::int8_t>(v->data, n, out); return true;
    case MAT_C_UINT8: convert<std::uint8_t>(v->data, n, out); return true;
    case MAT_C_INT16: convert<std::int16_t>(v->data, n, out); return true;
    case MAT_C_UINT16: convert<std::uint16_t>(v->data, n, out); return true;
    case MAT_C_INT32: convert<std::int32_t>(v->data, n, out); return true;
    case MAT_C_UINT32: convert<std::uint32_t>(v->data, n, out); return true;
    case MAT_C_INT64: convert<std::int64_t>(v->data, n, out); return true;
    case MAT_C_UINT64: convert<std::uint64_t>(v->data, n, out); return true;
    default: return false;
  }
}

bool text(const matvar_t* v, std::string* out) {
  out->clear();
  if (v == nullptr || v->class_type != MAT_C_CHAR) return false;
  const std::size_t n = element_count(v);
  if (n == 0) return true;
  const std::size_t unit = v->data_type == MAT_T_UINT16 || v->data_type == MAT_T_UTF16 ? 2 : 1;
  if (v->data == nullptr || v->nbytes / unit < n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    unsigned code = 0;
    if (v->data_type == MAT_T_UINT16 || v->data_type == MAT_T_UTF16)
      code = static_cast<const std::uint16_t*>(v->data)[i];
    else code = static_cast<const std::uint8_t*>(v->data)[i];
    out->push_back(static_cast<char>(code < 128 ? code : '?'));
  }
  return true;
}

}  // namespace ubd::mat
