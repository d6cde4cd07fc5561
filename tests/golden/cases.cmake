# Golden-image cases for the CLI: ptvr_golden_case(<name> <golden file> <compare limits>
# [CHECK_ONLY] ARGS <ptvr render arguments>). CHECK_ONLY: the case compares against a
# golden that another case owns (e.g. the GL renderer against the reference's golden),
# so regeneration leaves it alone. Included by tests/cli/CMakeLists.txt (one ctest each)
# and by tools/update-goldens.sh (regeneration). Mesh paths are relative to the source
# tree. Limits (see README "Image regression"):
#  - reference renderer: deterministic per ray (no order dependence), so the images differ
#    across machines only by libm rounding: max |diff| 1/255 in PNG (one quantisation
#    step), RMSE 0.1/255, and at most 0.1% of pixels off by more than 1/255.
set(PTVR_GOLDEN_REFERENCE_LIMITS --max-abs 0.0040 --rmse 0.0004 --max-fraction 0.001)
#  - EXR of the reference: float output, tolerance 1e-5 per channel (the reference's own
#    accuracy target), RMSE 1e-6.
set(PTVR_GOLDEN_REFERENCE_EXR_LIMITS --max-abs 1e-5 --rmse 1e-6 --max-fraction 0)

ptvr_golden_case(post_reference post_reference.png "${PTVR_GOLDEN_REFERENCE_LIMITS}"
  ARGS meshes/post.vtk --renderer reference --size 160,120 --elevation 35 --azimuth 20)
ptvr_golden_case(post_reference_exr post_reference.exr "${PTVR_GOLDEN_REFERENCE_EXR_LIMITS}"
  ARGS meshes/post.vtk --renderer reference --size 96,64 --elevation -60 --tf cool-warm
       --zoom 1.3)
# Bricks (issue #18): the mesh cut into bricks and drawn brick by brick, composited front
# to back, against the unbricked golden at its own float limits (the bricks' bound is
# RMSE 1e-5; measured max 7e-7).
ptvr_golden_case(post_reference_bricks_exr post_reference.exr "${PTVR_GOLDEN_REFERENCE_EXR_LIMITS}" CHECK_ONLY
  ARGS meshes/post.vtk --renderer reference --size 96,64 --elevation -60 --tf cool-warm
       --zoom 1.3 --brick-cells 1200)
ptvr_golden_case(post_reference_parallel post_reference_parallel.png "${PTVR_GOLDEN_REFERENCE_LIMITS}"
  ARGS meshes/post.vtk --renderer reference --size 128,128 --parallel --elevation 80
       --tf viridis --background 0.2,0.2,0.3)

#  - hapt on llvmpipe is deterministic run to run; another GL driver rasterises silhouette
#    pixels and rounds Psi differently. The limits are the issue's accuracy bar against the
#    exact reference (max 3/255), RMSE 0.5/255 and 0.5% of pixels off by > 1/255, so a
#    driver change passes and a real regression (a dropped cell, a wrong order, a wrong
#    segment) does not.
set(PTVR_GOLDEN_HAPT_LIMITS --max-abs 0.0118 --rmse 0.002 --max-fraction 0.005)
ptvr_golden_case(post_hapt post_hapt.png "${PTVR_GOLDEN_HAPT_LIMITS}"
  ARGS meshes/post.vtk --renderer hapt --size 160,120 --elevation 35 --azimuth 20)
# The same view as post_reference: the GL renderer against the exact reference's golden,
# at the same limits.
ptvr_golden_case(post_hapt_vs_reference post_reference.png "${PTVR_GOLDEN_HAPT_LIMITS}" CHECK_ONLY
  ARGS meshes/post.vtk --renderer hapt --size 160,120 --elevation 35 --azimuth 20)
ptvr_golden_case(post_hapt_mpvonc_osmesa post_hapt.png "${PTVR_GOLDEN_HAPT_LIMITS}" CHECK_ONLY
  ARGS meshes/post.vtk --renderer hapt --sorter mpvonc --backend osmesa --size 160,120
       --elevation 35 --azimuth 20)
