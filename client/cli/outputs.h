// File: outputs.h
// The files `bicameral mesh` writes: all of them or none. Each path is
// claimed (a temporary created beside it) before meshing, so a bad path
// fails at once, and the finished files are renamed into place only once
// every one has been written (core/io/staged_files.h).
#pragma once

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "client/cli/render_mesh.h"
#include "client/cli/run_mesh.h"
#include "core/io/staged_files.h"

namespace bicameral {

struct OutputFiles {
  std::string msh, vtk, vtu, obj, inp, bdf, report, edge_plot, png, svg;
  bool binary = false;   // MSH 4.1 binary
  std::string input;     // for the report
  std::string mode;      // "embedded" or the server list, for the report
  RenderOptions render;  // --png / --svg
  int threads = 0;       // formatting the MSH text (0 = one per core)

  // Every requested output as (flag, path), in the order they are written.
  std::vector<std::pair<std::string, std::string>> requested() const;
};

// Claims every requested path (InvalidArgument when two outputs name the
// same file, the I/O error of a path that cannot be created).
absl::Status claim_outputs(const OutputFiles& files, StagedFiles* staged);

// Writes every requested output of `outcome` into its claimed temporary,
// then renames them all into place; on any error none of them appears.
absl::Status write_outputs(const OutputFiles& files, const MeshOutcome& outcome, StagedFiles* staged);

}  // namespace bicameral
