/* OSMesa alone (no sidestep code): create, bind and destroy one context. Built with
   -fsanitize=address, LeakSanitizer reports Mesa 22.3.6's own allocations; scripts/lsan.supp
   suppresses exactly these. scripts/check-sanitizers.sh builds and runs it both ways. */
#include <GL/osmesa.h>
int main(void) {
  static unsigned char buffer[16 * 16 * 4];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, 0);
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16)) return 1;
  OSMesaDestroyContext(ctx);
  return 0;
}
