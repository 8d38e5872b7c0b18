# Bad input of every kind on every command (docs/errors.md), included by tests/verify/CMakeLists.txt: each case
# exits with the contract's code (2 bad input, 3 a structure that cannot be solved) and names the item. Cases
# that fail before a model is built are `unit`; those that build the model or the plant are `validation`.
if(NOT TARGET rtb)
  return()
endif()
set(bad ${CMAKE_CURRENT_BINARY_DIR}/bad_input)
file(MAKE_DIRECTORY ${bad})
file(WRITE ${bad}/a_file "not a folder\n")
file(MAKE_DIRECTORY ${bad}/a_folder.png)
file(MAKE_DIRECTORY ${bad}/a_folder.inp)
function(rtb_bad_input name label rc regex)
  rtb_cli_test(BadInput.${name} ${label} ${rc} "${regex}" "" ${ARGN})
endfunction()

# Command-line usage on every subcommand: an unknown option, an extra positional argument, a missing value, in the
# one `rtb: error: ... (see 'rtb COMMAND --help')` form with exit 2.
# (With the options a command requires, so that the unknown one is what CLI11 reports.)
set(needs_model --plate lower_left)
set(needs_compare --plate lower_left)
set(needs_lqr --b x.csv)
set(needs_render --out ${bad}/r.png)
set(needs_export --format calculix ${bad}/e.inp)
set(needs_sweep x.json --out ${bad}/s)
set(needs_run --out ${bad}/r)
foreach(cmd config static modes thermal model compare adjust calibrate deploy lqr render export pattern sweep run)
  rtb_bad_input(${cmd}UnknownOption unit 2 "rtb: error: The following argument was not expected: --no-such-option \\(see 'rtb ${cmd} --help'\\)"
                ${cmd} ${needs_${cmd}} --no-such-option)
endforeach()
foreach(cmd static modes thermal model compare adjust calibrate deploy render export pattern run)
  rtb_bad_input(${cmd}MissingValue unit 2 "rtb: error: --config: 1 required TEXT missing \\(see 'rtb ${cmd} --help'\\)"
                ${cmd} --config)
endforeach()
rtb_bad_input(StaticExtraPositional unit 2 "rtb: error: The following argument was not expected: extra" static extra)
rtb_bad_input(ModelMethodNotInSet unit 2 "rtb: error: --method: fuzzy not in \\{paper,modal" model --plate lower_left --method fuzzy)
rtb_bad_input(SweepMissingCampaign unit 2 "rtb: error: campaign is required" sweep)

# Integers that do not fit are refused by value on every option that reads one, never wrapped.
rtb_bad_input(ModesCountWraps unit 2 "rtb: error: Could not convert: --count = 4294967297" modes --count 4294967297)
rtb_bad_input(RenderModeWraps unit 2 "rtb: error: Could not convert: --mode = 4294967297"
              render --what mode --mode 4294967297 --out ${bad}/m.png)
rtb_bad_input(PatternSubdivisionsWrap unit 2 "rtb: error: Could not convert: --subdivisions = 4294967297"
              pattern --subdivisions 4294967297)
rtb_bad_input(AdjustStepsWrap unit 2 "rtb: error: --steps: Value 4294967297 not in range" adjust --steps 4294967297)
rtb_bad_input(CalibrateAdjustmentsWrap unit 2 "rtb: error: --adjustments: Value 4294967297 not in range"
              calibrate --adjustments 4294967297)
rtb_bad_input(SweepJobsWrap unit 2 "rtb: error: --jobs: Value 4294967297 not in range" sweep x.json --out ${bad}/s --jobs 4294967297)
rtb_bad_input(MaxDofWraps unit 2 "rtb: error: --max-dof: Value 18446744073709551617 not in range|Could not convert: --max-dof"
              static --max-dof 18446744073709551617)
rtb_bad_input(AdjustSeedNegative unit 2 "rtb: error: --seed: Value -1 not in range" adjust --seed -1)
rtb_bad_input(AdjustSeedWraps unit 2 "rtb: error: --seed: Value 18446744073709551617 not in range"
              adjust --seed 18446744073709551617)
rtb_bad_input(ThermalHourOverflows unit 2 "rtb: error: .*hour = inf must be a local solar time in \\[0, 24\\)" thermal --hour 1e400)
rtb_bad_input(ThermalHourNan unit 2 "rtb: error: .*hour = nan must be a local solar time" thermal --hour nan)

# A folder as a description or a campaign is named as such.
rtb_bad_input(StaticConfigIsAFolder unit 2 "rtb: error: configuration file '.*bad_input' is a directory" static --config ${bad})
rtb_bad_input(SweepCampaignIsAFolder unit 2 "rtb: error: campaign file '.*bad_input' is not a readable file"
              sweep ${bad} --out ${bad}/sweep_dir)

# Output paths: every command that writes names the path the user gave, for a folder that cannot be made (procfs),
# a regular file where a folder is expected, and a folder where a file is expected.
foreach(cmd modes deploy)
  rtb_bad_input(${cmd}OutInProcfs unit 2 "rtb: error: cannot create output folder '/proc/rtb-bad-input'" ${cmd} --out /proc/rtb-bad-input)
  rtb_bad_input(${cmd}OutIsAFile unit 2 "rtb: error: output folder '.*a_file' exists and is not a folder" ${cmd} --out ${bad}/a_file)
endforeach()
rtb_bad_input(PatternOutInProcfs validation 2 "rtb: error: cannot create output folder '/proc/rtb-bad-input'"
              pattern --frequency-ghz 54 --out /proc/rtb-bad-input)
rtb_bad_input(AdjustOutIsAFile validation 2 "rtb: error: output folder '.*a_file' exists and is not a folder"
              adjust --steps 1 --out ${bad}/a_file)
rtb_bad_input(SweepOutInProcfs validation 2 "rtb: error: cannot create output folder '/proc/rtb-bad-input"
              sweep ${CMAKE_CURRENT_SOURCE_DIR}/data/campaign_one_task.json --out /proc/rtb-bad-input)
rtb_bad_input(RunOutIsAFile unit 2 "rtb: error: output folder '.*a_file' exists and is not a folder"
              run --no-validation --out ${bad}/a_file)
rtb_bad_input(ExportToAFolder validation 2 "rtb: error: cannot write '.*a_folder.inp': it is a folder"
              export --format calculix ${bad}/a_folder.inp)
rtb_bad_input(RenderToAFolder validation 2 "rtb: error: cannot write '.*a_folder.png': it is a folder"
              render --out ${bad}/a_folder.png)
rtb_bad_input(RenderOutInProcfs validation 2 "rtb: error: cannot write '/proc/rtb-bad-input.png'"
              render --out /proc/rtb-bad-input.png)

# The default antenna with a change (string(JSON SET) on core/default_antenna.json), written to bad/<name>.json.
file(READ ${PROJECT_SOURCE_DIR}/core/default_antenna.json antenna)
function(rtb_write_variant name doc)
  file(WRITE ${bad}/${name}.json "${doc}")
endfunction()

# Supports that leave a free rigid-body motion: refused by `rtb config --check` (exit 3, as `rtb static`), naming
# the part, what holds it and the motion (bodies/free_motion_check.h).
set(doc "${antenna}")
string(JSON n LENGTH "${doc}" mounts)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})  # keep every mount but lower_left's two
  string(JSON m GET "${antenna}" mounts ${i})
  string(JSON mname GET "${m}" name)
  if(mname MATCHES "^lower_left")
    continue()
  endif()
  list(APPEND kept "${m}")
endforeach()
list(JOIN kept "," kept_json)
string(JSON doc SET "${antenna}" mounts "[${kept_json}]")
rtb_write_variant(plate_on_stacks "${doc}")
rtb_bad_input(CheckPlateOnStacksSlides unit 3
  "rtb: model error: .*plate_on_stacks.json: .*plate 'lower_left' \\(held by 8 stacks \\(axial only\\), no mount spring, no held node component\\) can translate along x, translate along y, rotate about an axis along z"
  config --check ${bad}/plate_on_stacks.json)
rtb_bad_input(StaticPlateOnStacksSlides validation 3 "rtb: model error: .*not supported against every rigid motion"
  static --config ${bad}/plate_on_stacks.json)
set(doc "${antenna}")
string(JSON n LENGTH "${doc}" truss nodes)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON doc SET "${doc}" truss nodes ${i} fix "\"none\"")
endforeach()
string(JSON doc SET "${doc}" supports "[]")
rtb_write_variant(unheld_antenna "${doc}")
rtb_bad_input(CheckUnheldAntennaMovesAsOne unit 3
  "rtb: model error: .*unheld_antenna.json: the supports, mounts and stacks leave [0-9]+ free rigid-body motions.*plate 'retainer'.* and the truss of 84 members .* together .* can translate along x, translate along y, translate along z, rotate about an axis along z"
  config --check ${bad}/unheld_antenna.json)
string(JSON doc SET "${antenna}" supports "[]")
foreach(i RANGE ${last})  # every held truss node on a roller: held along z only
  string(JSON held ERROR_VARIABLE none GET "${doc}" truss nodes ${i} fix)
  if(NOT none)
    string(JSON doc SET "${doc}" truss nodes ${i} fix "[\"z\"]")
  endif()
endforeach()
rtb_write_variant(truss_on_rollers "${doc}")
rtb_bad_input(CheckTrussOnRollers unit 3
  "rtb: model error: .*together .*can translate along x, translate along y, rotate about an axis along z"
  config --check ${bad}/truss_on_rollers.json)
file(READ ${PROJECT_SOURCE_DIR}/examples/validation/ss_plate_uniform.json plate_json)
string(JSON doc SET "${plate_json}" plates 0 edges "[\"free\", \"free\", \"free\", \"free\"]")
rtb_write_variant(free_plate "${doc}")
rtb_bad_input(CheckFreePlate unit 3
  "rtb: model error: .*free_plate.json: .*6 free rigid-body motions.*plate 'square' \\(held by no stack.*\\) can translate along x, translate along y, translate along z, rotate about an axis along x"
  config --check ${bad}/free_plate.json)
file(READ ${PROJECT_SOURCE_DIR}/examples/validation/cantilever_beam.json beam_json)
string(JSON doc SET "${beam_json}" beams 0 start_fix "[\"x\", \"y\", \"z\"]")
rtb_write_variant(pinned_beam "${doc}")
rtb_bad_input(CheckPinnedBeamRotates unit 3
  "rtb: model error: .*pinned_beam.json: .*beam 'cantilever' .* can rotate about an axis along x through \\(1, 0, 0\\) m, rotate about an axis along y through \\(0, 0, 0\\) m, rotate about an axis along z through \\(0, 0, 0\\) m"
  config --check ${bad}/pinned_beam.json)
foreach(example validation/cantilever_beam validation/clamped_plate_uniform validation/sandwich_ss_plate_uniform
                validation/ss_plate_point validation/ss_plate_uniform variants/paper_literal_supports)
  string(REPLACE "/" "_" ename ${example})
  rtb_bad_input(CheckPasses_${ename} unit 0 "description is valid" config --check ${PROJECT_SOURCE_DIR}/examples/${example}.json)
endforeach()

# A description without load cases: `rtb static` has nothing to solve (exit 2), so `config --check` refuses it too.
string(JSON doc REMOVE "${antenna}" load_cases)
rtb_write_variant(no_load_cases "${doc}")
rtb_bad_input(CheckNoLoadCases unit 2 "rtb: error: .*no_load_cases.json: load_cases: the description has no load case"
              config --check ${bad}/no_load_cases.json)
rtb_bad_input(StaticNoLoadCases unit 2 "rtb: error: .*no_load_cases.json: load_cases: the description has no load case"
              static --config ${bad}/no_load_cases.json)
# Values below the floors of bodies/structure_checks.h: accepted by the check before, then a mechanism (exit 3) in
# `rtb static` (truss shear modulus 1 Pa) or a static solve that ran for minutes (honeycomb core G 1e-300 Pa).
string(JSON doc SET "${antenna}" beam_materials m55j_box G_Pa 1)
rtb_write_variant(soft_truss "${doc}")
rtb_bad_input(CheckSoftTrussShear unit 2 "rtb: error: .*soft_truss.json: beam_materials.m55j_box.G_Pa: 1 Pa is outside \\[100000, 1e\\+13\\] Pa"
              config --check ${bad}/soft_truss.json)
string(JSON doc SET "${antenna}" plate_materials reflector_sandwich core G_L_Pa 1e-300)
rtb_write_variant(soft_core "${doc}")
rtb_bad_input(StaticSoftCore unit 2 "rtb: error: .*soft_core.json: plate_materials.reflector_sandwich.core.G_L_Pa: 1e-300 Pa is outside"
              static --config ${bad}/soft_core.json)

# Size: the memory estimate against the machine's available memory, with the limit raised past max_dof: every
# truss member in 1 000 000 elements is 5e8 degrees of freedom, about 1.5 TB by the estimate.
set(doc "${antenna}")
string(JSON n LENGTH "${doc}" truss members)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON doc SET "${doc}" truss members ${i} elements 1000000)
endforeach()
rtb_write_variant(huge_truss "${doc}")
rtb_bad_input(HugeTrussExceedsMemory unit 2
  "rtb: error: .*huge_truss.json: the model would need about [0-9.e+]+ GB of memory \\([0-9]+ degrees of freedom, .*non-zeros.*MemAvailable.*truss.members\\[0\\].elements \\(1000000\\)"
  config --check ${bad}/huge_truss.json --max-dof 1000000000)

# Errors of the model stage name the description's file, for every command that builds it.
string(JSON first_actuator GET "${antenna}" actuators 0)
string(JSON copy SET "${first_actuator}" name "\"LL1_twin\"")
string(JSON doc SET "${antenna}" actuators 40 "${copy}")
rtb_write_variant(twin_actuator "${doc}")
foreach(cmd static modes thermal pattern adjust)
  rtb_bad_input(${cmd}ModelErrorNamesTheFile unit 2 "rtb: error: [^ ]*twin_actuator.json: actuators\\[40\\] \\('LL1_twin'\\)"
                ${cmd} --config ${bad}/twin_actuator.json)
endforeach()
rtb_bad_input(EmbeddedDefaultIsNamed unit 2 "rtb: error: embedded default antenna: the model would have about"
              static --max-dof 100)

# Campaign files read integers the same way: a value that does not fit is refused by value with its key path.
file(WRITE ${bad}/campaign_draws.json
  "{\"name\": \"w\", \"axes\": {\"seasons\": [\"equinox\"], \"hours\": [12]}, \"monte_carlo\": {\"draws\": 4294967297}}\n")
rtb_bad_input(SweepDrawsWrap unit 2 "rtb: error: .*monte_carlo.draws: expected an integer in 0..100000, found 4294967297"
              sweep ${bad}/campaign_draws.json --out ${bad}/sweep_draws)
file(WRITE ${bad}/campaign_seed.json
  "{\"name\": \"w\", \"axes\": {\"seasons\": [\"equinox\"], \"hours\": [12]}, \"monte_carlo\": {\"seed\": -1, \"draws\": 1}}\n")
rtb_bad_input(SweepSeedNegative unit 2 "rtb: error: .*monte_carlo.seed: expected an integer in 0..9007199254740991, found -1"
              sweep ${bad}/campaign_seed.json --out ${bad}/sweep_seed)
