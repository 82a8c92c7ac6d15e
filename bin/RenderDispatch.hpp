#pragma once
// The CLI comes as two programs so that headless work does not pay for the render stack:
// `slungsim` links no OSMesa (LLVM) and no libav (measured: 78 MB of RSS at start with them,
// 6 MB without), and hands every command that renders to `slungsim-render` beside it, which is
// the same CLI with rendering, by exec (same pid, same arguments, same exit code).

namespace slungsim::cli {

/// True if these arguments render: `render ...`, or `run` with a video option (or --help, so
/// the help lists them).
bool needsRenderer(int argc, char** argv);

/// Replaces this process by `slungsim-render` (next to this executable) with the same
/// arguments. Returns only on failure, having printed why; the caller exits 1.
void execRenderer(char** argv);

}  // namespace slungsim::cli
