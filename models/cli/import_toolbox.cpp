// `ubd-offline import-toolbox MODEL.mat OUT.ubm`: converts a toolbox ACF detector into a ubd blob.
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "engine/cli/command.h"
#include "engine/cli/output_file.h"
#include "models/format/detector_blob.h"
#include "models/importer/toolbox_importer.h"

namespace {

int run_import_toolbox_checked(int argc, char** argv) {
  if (argc != 3 || std::strcmp(argv[1], "--help") == 0) {
    std::fprintf(stderr,
                 "usage: ubd-offline import-toolbox MODEL.mat OUT.ubm\n"
                 "  converts a detector trained by Dollar's toolbox (acfTrain; MAT v5 struct `detector`)\n"
                 "  into a ubd detector blob (models/format/BLOB_FORMAT.md)\n");
    return argc == 2 && std::strcmp(argv[1], "--help") == 0 ? 0 : 2;
  }
  if (ubd::cli::same_file(argv[1], argv[2])) {
    std::fprintf(stderr, "ubd-offline import-toolbox: OUT.ubm is the input; refusing to write over it\n");
    return 2;
  }
  ubd::DetectorModelData model;
  ubd::ToolboxImportReport report;
  std::string error;
  if (!ubd::import_toolbox_detector(argv[1], &model, &report, &error)) {
    std::fprintf(stderr, "ubd-offline import-toolbox: %s\n", error.c_str());
    return 1;
  }
  // Complete or absent: a temporary file beside OUT.ubm, renamed when written.
  std::size_t blob_bytes = 0;
  if (!ubd::write_detector_blob(model, argv[2], "the imported model is invalid: ", &blob_bytes, &error)) {
    std::fprintf(stderr, "ubd-offline import-toolbox: %s\n", error.c_str());
    return 1;
  }
  const auto& p = model.params;
  std::printf("%s: %d trees of %d nodes (%s), window %dx%d padded %dx%d, stride %d, shrink %d -> %s (%zu bytes)\n",
              report.name.empty() ? argv[1] : report.name.c_str(), report.trees, report.nodes_per_tree,
              report.depth == 2 ? "depth 2" : "general depth", p.model_h, p.model_w, p.padded_h, p.padded_w, p.stride,
              p.shrink, argv[2], blob_bytes);
  return 0;
}

// matio and the importer may throw (std::bad_alloc on a huge but well-formed variable).
int run_import_toolbox(int argc, char** argv) {
  try {
    return run_import_toolbox_checked(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "ubd-offline import-toolbox: out of memory reading %s\n", argc > 1 ? argv[1] : "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ubd-offline import-toolbox: %s\n", e.what());
  }
  return 1;
}

}  // namespace

// Registered by hand: the command name has a hyphen, which UBD_COMMAND's identifier cannot.
static const int registered_import_toolbox = ubd::cli::register_command(
    "import-toolbox", "convert a toolbox ACF detector (.mat) into a ubd blob", run_import_toolbox);
