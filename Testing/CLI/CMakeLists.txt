# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Tests of the viewer (Examples/Viewer), of the other programs' command lines
# and of the pipeline examples. Every test runs a program through
# vtkVarianceOcclusionCLITest (see its header comment): it checks the exit
# status, that a failure says one line, the output, and the image against
# Testing/Data/Baseline by vtkTesting's comparison.
add_executable(vtkVarianceOcclusionCLITest vtkVarianceOcclusionCLITest.cxx)
target_link_libraries(vtkVarianceOcclusionCLITest PRIVATE
  VTK::RenderingVarianceOcclusion VTK::TestingVarianceOcclusion VTK::IOImage VTK::IOXML VTK::TestingRendering VTK::vtksys)

# The input path's fuzz driver: mutated MetaImage and NRRD files through the
# header check and VTK's readers (scripts/fuzz.sh runs it longer).
add_executable(vtkVarianceOcclusionInputFuzz vtkVarianceOcclusionInputFuzz.cxx)
target_link_libraries(vtkVarianceOcclusionInputFuzz PRIVATE
  vtkVarianceOcclusionVolumeCheck VTK::IOImage VTK::CommonCore VTK::vtksys)

set(_cli_baselines "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline")
set(_cli_out "${CMAKE_BINARY_DIR}/Testing/Temporary/CLI")
set(_cli_volumes "${_cli_out}/volumes")
set(_cli_scans "${VARIANCE_OCCLUSION_DATA_DIRECTORY}")
file(MAKE_DIRECTORY "${_cli_out}")

# vo_cli_test(NAME [driver options] -- program args): one ctest test.
function (vo_cli_test name)
  add_test(NAME "${name}"
    COMMAND vtkVarianceOcclusionCLITest run --temp "${_cli_out}/${name}" ${ARGN})
  set_tests_properties("${name}" PROPERTIES
    SKIP_RETURN_CODE 77 LABELS "RenderingVarianceOcclusion;CLI" TIMEOUT 300)
endfunction ()

set(_viewer "$<TARGET_FILE:vtkVarianceOcclusionViewer>")

vo_cli_test(TestVarianceOcclusionRenderHelp
  --stdout "Usage: vtkVarianceOcclusionViewer.*--interactive.*--shadows"
  -- "${_viewer}" --help)

# The default scene, as scripts/run-demo.sh shows it, at 300 x 300.
# A correct picture: on a blue-grey background, the cream synthetic scene in a
# three-quarter view from above: a floor, a bowl holding a ball, a torus, an
# open box with a smaller box in it and a slab on a post over the floor, lit
# from above and a little behind, so that the tops are bright and the sides
# facing the viewer darker. Ambient occlusion darkens the creases: the
# torus's hole, the bowl's inside around the ball, the box's inner corners
# and the floor along the box's walls; the slab's top and the open floor keep
# the plain Phong shade.
vo_cli_test(TestVarianceOcclusionRenderDefault
  --image "${_cli_out}/render-default.png"
  --baseline "${_cli_baselines}/TestVarianceOcclusionRenderDefault.png"
  --stdout "isovalue 110: midway between the scene's outside and inside values.*occlusion map: 4 levels.*time: load [0-9]+ ms, map [0-9]+ ms, first frame [0-9]+ ms, per frame [0-9]+ ms.*wrote "
  -- "${_viewer}" --size 300,300 --frames 2
     --output "${_cli_out}/render-default.png")

# The same view, occlusion only, from 3 map levels at a given isovalue.
# A correct picture: the scene in white and greys on the background, white
# where nothing is near (open floor, the slab's top, the tops of the box and
# the torus), grey to near black in the creases: the bowl's inside under its
# rim and around the ball, the torus's hole, the floor along the box's walls
# and the box's inner corners; no shading, no highlights.
vo_cli_test(TestVarianceOcclusionRenderOcclusionOnly
  --image "${_cli_out}/render-occlusion-only.png"
  --baseline "${_cli_baselines}/TestVarianceOcclusionRenderOcclusionOnly.png"
  -- "${_viewer}" --size 300,300 --frames 0 --view occlusion --levels 3
     --isovalue 100 --output "${_cli_out}/render-occlusion-only.png")

# Soft shadows from the default light (above, a little left and behind).
# A correct picture: the default picture with shadows falling toward the
# viewer and to the right: the floor in front of the box and of the post,
# and the floor between the bowl and the torus, darker than in the default
# picture, with blurred edges; the tops stay as bright.
vo_cli_test(TestVarianceOcclusionRenderSoftShadows
  --image "${_cli_out}/render-soft-shadows.png"
  --baseline "${_cli_baselines}/TestVarianceOcclusionRenderSoftShadows.png"
  --stdout "wrote "
  -- "${_viewer}" --size 300,300 --frames 0 --shadows soft --light-size 0.15
     --output "${_cli_out}/render-soft-shadows.png")

# The window's keys and the coarser sampling while moving, by replaying a
# vtkInteractorEventRecorder log: help off, occlusion off and on, shadows
# hard then soft, the three views, isovalue up twice and down once, a drag.
# No baseline: the window shows the measured frame time.
vo_cli_test(TestVarianceOcclusionRenderKeys
  --stdout "help hidden occlusion off occlusion on shadows hard shadows soft view occlusion only view shadow only view shaded isovalue [0-9.]+ isovalue [0-9.]+ isovalue [0-9.]+ moved: 3 frames, median [0-9]+ ms at a 3x longer ray step wrote "
  -- "${_viewer}" --scene-resolution 48 --size 128,128 --frames 0
     --play "${CMAKE_CURRENT_SOURCE_DIR}/TestVarianceOcclusionRenderKeys.log"
     --output "${_cli_out}/render-keys.png")

# Every format the viewer reads, written by the driver from one small scene:
# each must report the same dimensions, type, spacing and range, and render.
# NRRD and DICOM have no VTK writer: the driver writes them by hand (DICOM as
# a folder of 24 uint16 slices, which vtkDICOMImageReader reads mirrored in y
# and z, its own convention; the test checks what it reports).
add_test(NAME TestVarianceOcclusionRenderWriteVolumes
  COMMAND vtkVarianceOcclusionCLITest write-volumes "${_cli_volumes}")
set_tests_properties(TestVarianceOcclusionRenderWriteVolumes PROPERTIES
  FIXTURES_SETUP vo_cli_volumes LABELS "RenderingVarianceOcclusion;CLI")
set(_scene_info "24 x 24 x 24 unsigned char, spacing 0.0869565 0.0869565 0.0869565, range \\[20, 200\\].*isovalue [0-9.]+: the lower of Otsu")
foreach (_format IN ITEMS mha vti nrrd nhdr raw)
  set(_extra)
  if (_format STREQUAL "raw")
    set(_extra --raw-dims 24,24,24 --raw-type uint8 --raw-spacing 0.0869565,0.0869565,0.0869565)
  endif ()
  vo_cli_test(TestVarianceOcclusionRenderRead-${_format}
    --stdout "${_scene_info}.*wrote "
    -- "${_viewer}" "${_cli_volumes}/scene.${_format}" ${_extra} --size 64,64 --frames 0
       --output "${_cli_out}/read-${_format}.png")
  set_tests_properties(TestVarianceOcclusionRenderRead-${_format} PROPERTIES
    FIXTURES_REQUIRED vo_cli_volumes)
endforeach ()
vo_cli_test(TestVarianceOcclusionRenderRead-dicom
  --stdout "24 x 24 x 24 unsigned short, spacing 0.0869565 0.0869565 0.0869565, range \\[20, 200\\].*wrote "
  -- "${_viewer}" "${_cli_volumes}/dicom" --size 64,64 --frames 0
     --output "${_cli_out}/read-dicom.png")
set_tests_properties(TestVarianceOcclusionRenderRead-dicom PROPERTIES
  FIXTURES_REQUIRED vo_cli_volumes)

# Two components, the scene first: the automatic isovalue is the scene's
# (the histogram is of the component the mapper draws).
vo_cli_test(TestVarianceOcclusionRenderTwoComponents
  --stdout "isovalue 46.4655: the lower of Otsu.*wrote "
  -- "${_viewer}" "${_cli_volumes}/two-components.vti" --size 64,64 --frames 0
     --output "${_cli_out}/two-components.png")
set_tests_properties(TestVarianceOcclusionRenderTwoComponents PROPERTIES
  FIXTURES_REQUIRED vo_cli_volumes)

# --mask-above: voxels from 150 up become the lowest value (20).
vo_cli_test(TestVarianceOcclusionRenderMaskAbove
  --stdout "range \\[20, 14[0-9.]+\\].*wrote "
  -- "${_viewer}" "${_cli_volumes}/scene.mha" --mask-above 150 --size 64,64 --frames 0
     --output "${_cli_out}/mask-above.png")
set_tests_properties(TestVarianceOcclusionRenderMaskAbove PROPERTIES
  FIXTURES_REQUIRED vo_cli_volumes)

# Bad input: one line on stderr saying what is wrong, a non-zero exit.
function (vo_cli_bad name message)
  vo_cli_test(TestVarianceOcclusionRenderBad-${name}
    --fail --stderr "^vtkVarianceOcclusionViewer: .*${message}"
    -- "${_viewer}" --size 64,64 --frames 0 --output "${_cli_out}/bad-${name}.png" ${ARGN})
  set_tests_properties(TestVarianceOcclusionRenderBad-${name} PROPERTIES
    FIXTURES_REQUIRED vo_cli_volumes)
endfunction ()
vo_cli_bad(MissingFile "cannot read .*no such file" "${_cli_volumes}/absent.mha")
vo_cli_bad(NotDicom "cannot read .*DICOM" "${_cli_volumes}/empty-folder")
vo_cli_bad(UnknownFormat "unknown format" "${_cli_volumes}/unknown.xyz")
vo_cli_bad(CorruptFile "cannot read: .*corrupt.mha. names a data file .missing.raw. that does not exist" "${_cli_volumes}/corrupt.mha")
vo_cli_bad(TruncatedRaw "needs 13824 bytes, the file has 100"
  "${_cli_volumes}/truncated.raw" --raw-dims 24,24,24)
# Hostile headers, refused before VTK's readers allocate by them (they
# overflowed a heap buffer, aborted, threw bad_alloc, or read uninitialised
# memory and exited 0).
vo_cli_bad(NDims4 "NDims = 4: only 3-D volumes" "${_cli_volumes}/ndims4.mha")
vo_cli_bad(RandomBytes "is not a MetaImage file" "${_cli_volumes}/random.mha")
vo_cli_bad(HugeDimensions "more than the memory budget" "${_cli_volumes}/huge.mha")
vo_cli_bad(NegativeDimension "declares a size of -5 voxels" "${_cli_volumes}/negative.mha")
vo_cli_bad(HugeCompressedSize "declares 99999999999 compressed bytes"
  "${_cli_volumes}/compressed-size.mha")
vo_cli_bad(TruncatedMetaImage "declares 4096 bytes of voxels, the file holds 100: truncated"
  "${_cli_volumes}/truncated.mha")
vo_cli_bad(FiveGigabytes "declares 5368709120 bytes of voxels, the file holds 32768"
  "${_cli_volumes}/five-gigabytes.mha")
vo_cli_bad(MemoryLimit "more than the memory budget of 0 MiB" --memory-limit 0.001
  "${_cli_volumes}/scene.mha")
vo_cli_bad(Channels "ElementNumberOfChannels = 1000" "${_cli_volumes}/channels.mha")
# MetaIO reads a short zlib stream into its buffer without a word.
vo_cli_bad(TruncatedCompressed "declares 32768 bytes of voxels, its compressed data inflates to 1000: truncated"
  "${CMAKE_SOURCE_DIR}/Testing/Data/Fuzz/input-corpus/mha-compressed-stream-truncated.mha")
vo_cli_bad(NrrdDimension "dimension '5'" "${_cli_volumes}/dimension5.nrrd")
vo_cli_bad(TruncatedNrrd "the file holds 100: truncated" "${_cli_volumes}/truncated.nrrd")
# VTK 9.6's NRRD reader aborts the process on a spacing that is no number.
vo_cli_bad(NrrdSpacings "has spacings 'raw': numbers or nan"
  "${CMAKE_SOURCE_DIR}/Testing/Data/Fuzz/input-corpus/nrrd-spacings-not-a-number.nrrd")
vo_cli_bad(UnknownOption "unknown option '--bogus'" --bogus)
vo_cli_bad(BadNumber "--strength expects a number" --strength abc)
vo_cli_bad(BadChoice "--shadows expects none, hard or soft" --shadows blurry)
vo_cli_bad(IsovalueOutOfRange "outside the data range" --scene-resolution 16 --isovalue 1000)
vo_cli_bad(EmptyVolume "empty volume" "${_cli_volumes}/empty.vti")
vo_cli_bad(ConstantVolume "constant" "${_cli_volumes}/constant.mha")
vo_cli_bad(MissingEvents "cannot read the events" --play "${_cli_volumes}/absent.log")
vo_cli_bad(UnwritableOutput "cannot write" --scene-resolution 16
  --output "${_cli_out}/no/such/folder/out.png")
# Composite blending (--blend composite): the transfer function of a preset
# or of a ParaView color map file (Testing/Data/ColorMaps), with occlusion
# and soft shadows. No baseline: they check that the scene renders and says
# which transfer function it used.
set(_cli_colormaps "${CMAKE_SOURCE_DIR}/Testing/Data/ColorMaps")
vo_cli_test(TestVarianceOcclusionRenderComposite
  --stdout "occlusion map: [0-9]+ levels.*composite: preset skin-and-bone in fractions of the range.*wrote "
  -- "${_viewer}" --blend composite --preset skin-and-bone --shadows soft --scene-resolution 48
     --size 96,96 --frames 0 --output "${_cli_out}/composite.png")
vo_cli_test(TestVarianceOcclusionRenderCompositePerSample
  --stdout "occlusion map: [0-9]+ levels.*wrote "
  -- "${_viewer}" --blend composite --per-sample-effects --scene-resolution 48
     --size 64,64 --frames 0 --output "${_cli_out}/composite-per-sample.png")
vo_cli_test(TestVarianceOcclusionRenderCompositeColorMap
  --stdout "composite: color map 'Bone \\(scene\\)' with its opacity.*wrote "
  -- "${_viewer}" --blend composite --colormap "${_cli_colormaps}/bone.json"
     --composite-model opacity-map --opacity-level 0.1 --scene-resolution 48 --size 96,96
     --frames 0 --output "${_cli_out}/composite-colormap.png")
vo_cli_bad(BadColorMap "cannot read the color map .*bad.json.: not valid JSON: Line [0-9]+, Column [0-9]+: "
  --blend composite --colormap "${_cli_colormaps}/bad.json" --scene-resolution 16)
vo_cli_bad(MissingColorMap "cannot read the color map .*absent.json.: no such file"
  --blend composite --colormap "${_cli_colormaps}/absent.json" --scene-resolution 16)
vo_cli_bad(UnknownPreset "--preset expects bone or skin-and-bone, got 'skull'"
  --blend composite --preset skull)
vo_cli_bad(PresetNeedsComposite "--preset and --colormap need --blend composite" --preset bone)
vo_cli_bad(BadCompositeModel "--composite-model expects scalar-moments or opacity-map"
  --blend composite --composite-model moments)
vo_cli_bad(BadBlend "--blend expects isosurface or composite, got 'mip'" --blend mip)

# Debian's VTK would abort with no X display; the viewer says so first.
vo_cli_bad(NoDisplay "no X display")
set_tests_properties(TestVarianceOcclusionRenderBad-NoDisplay PROPERTIES ENVIRONMENT "DISPLAY=")
# Last, so that nothing follows the option that lacks its value.
vo_cli_test(TestVarianceOcclusionRenderBad-MissingValue
  --fail --stderr "^vtkVarianceOcclusionViewer: option '--isovalue' needs a value"
  -- "${_viewer}" --isovalue)

# The other programs read their options through the same library
# (Examples/Cli): the same help, and the same one-line errors for the same
# options.
foreach (_program IN ITEMS FidelityReport MapBenchmark MapperBenchmark)
  vo_cli_test(TestVarianceOcclusionProgramHelp-${_program}
    --stdout "^Usage: vtkVarianceOcclusion${_program} .*--help"
    -- "$<TARGET_FILE:vtkVarianceOcclusion${_program}>" --help)
endforeach ()
function (vo_cli_program_bad name program message)
  vo_cli_test(TestVarianceOcclusionProgramBad-${name}
    --fail --stderr "^vtkVarianceOcclusion${program}: ${message}"
    -- "$<TARGET_FILE:vtkVarianceOcclusion${program}>" ${ARGN})
endfunction ()
vo_cli_program_bad(ReportThreshold FidelityReport
  "--threshold expects half-voxel-below, isovalue or a number, got 'bogus'" --threshold bogus)
vo_cli_program_bad(ReportBound FidelityReport
  "--bound expects chebyshev, four-moment-upper, four-moment-lower, four-moment-midpoint or four-moment-blend, got 'cheb'" --bound cheb)
vo_cli_program_bad(ReportSize FidelityReport "--size expects a square" --size 64,32)
vo_cli_program_bad(ReportLevels FidelityReport "--levels expects an integer from 1 to 8"
  --levels 9)
vo_cli_program_bad(ReportCase FidelityReport "a case is name:isovalue" engine)
vo_cli_program_bad(MapSizes MapBenchmark "--sizes expects comma-separated integers"
  --sizes 128,x)
vo_cli_program_bad(MapArgument MapBenchmark "unexpected argument 'extra'" extra)
vo_cli_program_bad(MapperSize MapperBenchmark "--size expects N or W,H" --size 2)
vo_cli_program_bad(MapperFrames MapperBenchmark "option '--frames' needs a value" --frames)
vo_cli_program_bad(MapperUnknown MapperBenchmark "unknown option '--bogus'" --bogus)
# The viewer's words are the report's: the same table, the same message.
vo_cli_bad(BadCombine "--combine expects maximum or average, got 'avg'" --combine avg)
vo_cli_bad(BadThreshold "--threshold expects half-voxel-below, isovalue or a number" --threshold x)
vo_cli_bad(BadEstimator "--estimator expects chebyshev, four-moment-upper" --estimator upper)
vo_cli_bad(BadSampling "--sampling expects normal or cones, got 'cone'" --sampling cone)
vo_cli_bad(BadCones "--cones expects an integer from 1 to 16" --cones 17)
vo_cli_bad(BadLevels "--levels expects an integer from 1 to 8" --levels 0)

# A real scan (../shared/data, see its README), when it is there.
vo_cli_test(TestVarianceOcclusionRenderScan
  --needs "${_cli_scans}/headsq.mha"
  --stdout "64 x 64 x 93 short, spacing 3.2 3.2 1.5.*isovalue 1150.*wrote "
  -- "${_viewer}" "${_cli_scans}/headsq.mha" --isovalue 1150 --size 128,128 --frames 1
     --output "${_cli_out}/scan-headsq.png")

# The pipeline examples, C++ and Python, draw the same picture.
# A correct picture: the synthetic scene, smaller, in a steeper view than the
# viewer's on a dark background, with darker creases as in the default test.
vo_cli_test(TestVarianceOcclusionRenderExampleCxx
  --image "${_cli_out}/example-cxx.png"
  --baseline "${_cli_baselines}/TestVarianceOcclusionRenderExample.png"
  -- "$<TARGET_FILE:VarianceOcclusionPipeline>" -o "${_cli_out}/example-cxx.png")
if (TARGET VarianceOcclusion::Python)
  vo_cli_test(TestVarianceOcclusionExamplePython
    --image "${_cli_out}/example-python.png"
    --baseline "${_cli_baselines}/TestVarianceOcclusionRenderExample.png"
    -- "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Examples/Python/variance_occlusion_pipeline.py"
       -o "${_cli_out}/example-python.png")
  set_tests_properties(TestVarianceOcclusionExamplePython PROPERTIES ENVIRONMENT
    "PYTHONPATH=${VARIANCE_OCCLUSION_PYTHONPATH};LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
endif ()

# 400 mutated files and the crash corpus, bounded by the timeout.
add_test(NAME TestVarianceOcclusionInputFuzz
  COMMAND vtkVarianceOcclusionInputFuzz "${_cli_out}/fuzz" 400 1
    "${CMAKE_SOURCE_DIR}/Testing/Data/Fuzz/input-corpus")
set_tests_properties(TestVarianceOcclusionInputFuzz PROPERTIES
  LABELS "RenderingVarianceOcclusion;CLI" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "no crash")
