# The converter, one room per stage family. Each room is one library named like its folder;
# dependencies point one way, from the top of this list down:
#   tools    → convert, synth, export  the command-line tools (mains only parse, call and print)
#   convert  → compress, fit, capture  lfmconvert's pipeline: orchestration, stage timing, report
#              and distribute          (and the split of its fitting between MPI ranks)
#   distribute → lfmformat             the processes of an MPI job (one process without MPI)
#   compress → fit, decode, capture    segmentation, atlases, VQ, BC1, map errors
#   export   → decode, capture         lfminfo's exports: glTF of the diffuse layer, atlases as DDS/EXR
#   synth    → capture                 the ray-traced ground-truth capture generator
#   decode   → capture                 CPU reference decoder and renderer of .lfm files
#   fit      → capture                 visibility, resampling, view interpolation, factorisation
#   capture  → lfmformat               meshes, cameras, images; also linked by app/ (lfmview)
add_subdirectory(capture)
add_subdirectory(raytrace)
add_subdirectory(fit)
add_subdirectory(decode)
add_subdirectory(compress)
add_subdirectory(synth)
add_subdirectory(export)
add_subdirectory(distribute)
add_subdirectory(convert)
add_subdirectory(tools)
