/* kernels.ld - where the step kernels go (par.h, PAR_KERNEL).
 *
 * Added to the linker's default script (INSERT): the kernels' section
 * .text.vmstep becomes an output section of its own, before .text and at
 * a page boundary, with the objects in the order the link reads them.
 * Nothing outside the kernels then moves them, so their place in the
 * instruction cache's lines and pages is set by their own code alone.
 * KERNEL_PAD (bytes, default 0) shifts them all; the value in the Makefile
 * was chosen by measurement (docs/PERFORMANCE.md, session 15). */
SECTIONS
{
  /* the pad is in the section's address, not its contents, so that a
   * program without kernels gets no section at all (a section holding
   * only a pad would be writable and make the text segment so) */
  .text.vmstep (ALIGN(4096) + (DEFINED(KERNEL_PAD) ? KERNEL_PAD : 0)) :
  {
    *(.text.vmstep)
  }
}
INSERT BEFORE .text;
