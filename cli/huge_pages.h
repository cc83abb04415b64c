// Starting a rendering command over again with glibc's malloc on transparent huge pages.
#pragma once

namespace shadecheck::cli {

// For the commands that render (verify, render, mutate, sweep, report): when the kernel
// gives huge pages only to memory that asks for them (transparent_hugepage "madvise")
// and glibc's malloc has not been told to ask, executes this program again with
// GLIBC_TUNABLES=glibc.malloc.hugetlb=1 added, the same arguments and the rest of the
// environment; returns when it does not (or cannot), the process going on as it is.
// Why: GL's render targets and vertex buffers, Embree's BVH and the OBJ reader's arrays
// are fresh memory, at about 7 us a 4 KiB page here (PLATFORM_FACTS.md); README "Time"
// has the measured gain and the cost of the second start. SHADECHECK_HUGE_PAGES=0 keeps
// the process as it is; so do a sanitizer build and a run under valgrind.
void restartOnHugePagesIfUseful(int argc, char** argv);

}  // namespace shadecheck::cli
