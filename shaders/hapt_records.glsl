// The cell records of "--projection compute|cpu": what the exact path's projection of one
// cell leaves for the draw, one record per cell in drawing order, HAPT_RECORD_STRIDE vec4s
// each (hapt/CellRecords.h is the C++ side of this layout):
//   [0]  strip corners 0 and 1 (ray space, xy xy)   [1]  strip corners 2 and 3
//        an empty cell has four equal corners (its two triangles have no area); a
//        triangle repeats corner 2 as corner 3
//   [2..5] face planes (gPlane)   [6] linear scalar (gScalar)
//   iso-surfaces: [7] face values (gFaceValue), [8].x the constant-face bits (as float bits)
//   lit iso-surfaces: [9..12] the scaled vertex gradients (gGradient), xyz
// Written by hapt_project.comp (or the CPU, hapt/CpuProjection.h), read by hapt_cells.vert.
#if HAPT_ISO_NORMALS
#define HAPT_RECORD_STRIDE 13
#elif HAPT_ISO_COUNT > 0
#define HAPT_RECORD_STRIDE 9
#else
#define HAPT_RECORD_STRIDE 7
#endif
