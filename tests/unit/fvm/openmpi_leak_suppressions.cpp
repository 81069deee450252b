// Sanitizer defaults for the FVM unit tests, which start MPI (the hypre
// solver initialises it in a run without mpirun, hypre_struct_solver.hpp):
// OpenMPI keeps allocations of MPI_Init past MPI_Finalize, and LeakSanitizer
// reports them. They are suppressed by library, which needs the slow
// (DWARF) unwinder: OpenMPI's plugins lack frame pointers, so the fast one
// stops inside them. The sanitizer runtimes call these hooks; in a build
// without sanitizers nothing does. Options of ASAN_OPTIONS / LSAN_OPTIONS
// are read after these and win.
extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }

extern "C" const char* __lsan_default_suppressions() {
  return "leak:libmpi.so\n"
         "leak:libopen-pal.so\n"
         "leak:libopen-rte.so\n"
         "leak:libpmix.so\n"
         "leak:libhwloc.so\n"
         "leak:libevent\n"
         "leak:mca_\n";
}
