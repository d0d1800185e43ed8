/* A test preload library (LD_PRELOAD) for ParaView over MPI: on the MPI rank named by
 * PARTICLEAO_FAIL_XDISPLAY_TEST_RANK, the X connection that ParaView's rendering-capability test
 * opens (vtkPVRenderingCapabilitiesInformation::GetLocalCapabilities) fails, as about one X
 * connection in a dozen fails in this sandbox (shared/STACK.md); every other XOpenDisplay goes
 * to Xlib. ParaView does not abort on that failure: the rank goes on believing it cannot
 * render and takes another delivery path than the other ranks, and the run hangs. The tests run
 * pvbatch with --disable-xdisplay-test, which skips that connection; Parallel.xdisplay_test.3
 * checks that a failure there no longer hangs a run. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct _XDisplay Display;
/* Exported whatever the project's visibility preset: LD_PRELOAD must interpose them. */
#define EXPORTED __attribute__((visibility("default")))

/* Read by the test (ctypes) to know that this library is loaded and which rank it fails. */
EXPORTED int particleao_fail_xdisplay_test_rank = -1;

__attribute__((constructor)) static void particleao_fail_xdisplay_test_init(void)
{
  const char* rank = getenv("PARTICLEAO_FAIL_XDISPLAY_TEST_RANK");
  particleao_fail_xdisplay_test_rank = rank ? atoi(rank) : -1;
}

EXPORTED Display* XOpenDisplay(const char* name)
{
  typedef Display* (*OpenFunction)(const char*);
  static OpenFunction xlib = NULL;
  if (!xlib)
  {
    xlib = (OpenFunction)dlsym(RTLD_NEXT, "XOpenDisplay");
  }
  const char* rank = getenv("OMPI_COMM_WORLD_RANK");
  Dl_info caller;
  if (rank && atoi(rank) == particleao_fail_xdisplay_test_rank &&
    dladdr(__builtin_return_address(0), &caller) && caller.dli_sname &&
    strstr(caller.dli_sname, "GetLocalCapabilities"))
  {
    fprintf(stderr, "FailXDisplayTest: rank %s: ParaView's X display test fails (%s)\n", rank,
      caller.dli_sname);
    return NULL;
  }
  return xlib ? xlib(name) : NULL;
}
