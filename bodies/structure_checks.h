// The validation pass shared by every command and `rtb config --check`: what the structure model, the truth
// plant and the thermal model require of a description beyond its syntax (core/spec_json.h). Two stages:
// check_structure_spec before anything is allocated (coordinates finite and within kMaxCoordinate, material and
// section values within physical ranges, the size estimate of size_estimate.h against the description's max_dof
// and the machine's available memory), check_structure_model once points are snapped to nodes (distinct
// actuator nodes, actuators not on fully held nodes). build_structure_model calls both; each error is a
// ConfigError naming the key path and the item (the list: docs/errors.md).
#pragma once
#include "bodies/size_estimate.h"
#include "bodies/structure_model.h"
#include "core/structure_spec.h"

namespace rtb::bodies {

// Largest |coordinate| accepted anywhere in a description [m]: 200 times the 5 m antenna, far beyond any
// deployable reflector, and small enough that squares and paraboloid heights stay finite and well conditioned.
inline constexpr double kMaxCoordinate = 1e3;

// Physical ranges of material and section values, beyond which the elements' stiffness and mass lose every
// digit against the rest of the structure (the plant then fails with a torn element or a singular stiffness):
// moduli up to 1e13 Pa (ten times diamond's 1.05e12), densities up to 1e5 kg/m^3 (four times osmium's 22.6e3),
// section dimensions and thicknesses up to 10 m (twice the 5 m antenna), CTEs within +-1e-3/K (twenty times
// aluminium's 23e-6), piezo stiffness up to 1e12 N/m (a steel rod of 1 m^2 and 0.2 m).
inline constexpr double kMaxModulus = 1e13;       // [Pa]
inline constexpr double kMaxDensity = 1e5;        // [kg/m^3]
inline constexpr double kMaxSectionSize = 10;     // [m]
inline constexpr double kMaxCte = 1e-3;           // [1/K]
inline constexpr double kMaxStackStiffness = 1e12;  // [N/m]
// The floors of the same values: below them an element's stiffness falls under 1e-10 of its neighbours' (the
// static solver's singularity test, static_solver.cpp), so `rtb static` sees a mechanism where `config --check`
// saw a supported structure, or Newton stalls (a honeycomb core of G = 1 Pa). Each floor lies at a tenth or less of
// the softest or thinnest real material or part of its kind, so no real description is refused, and above every
// value seen to fail on the default antenna (values between the floor and the failures ran, and are refused only
// because nothing real is that soft): moduli from 1e5 Pa (a tenth of a soft elastomer's 1e6 Pa; the truss at G =
// 1 Pa was a mechanism, 1e3 Pa ran), plate layer thicknesses from 1e-5 m (a third of a 30 um thin ply; 1e-6 m
// ran), beam section widths and heights from 1e-3 m (a 1 mm rod; the truss at 0.1 mm was a mechanism) and box
// walls from 1e-4 m, stack stiffness from 1e5 N/m (a hundredth of the smallest multilayer stack's 10 N/um; 1e3
// N/m ran, 1e-3 N/m was a mechanism) and mount springs from 1e3 N/m (1e2 ran, 1e-3 was a mechanism).
inline constexpr double kMinModulus = 1e5;            // [Pa]
inline constexpr double kMinLayerThickness = 1e-5;    // [m]
inline constexpr double kMinSectionSize = 1e-3;       // [m]
inline constexpr double kMinWall = 1e-4;              // [m]
inline constexpr double kMinStackStiffness = 1e5;     // [N/m]
inline constexpr double kMinSpringStiffness = 1e3;    // [N/m]
// Beyond these the products of the stack law (n d33 V K_T, paper Eq. 15-17), the loads and the thermal network
// overflow or lose every digit (the plant reports non-finite forces): d33 up to 1e-7 m/V (forty times the 2.5e-9 of
// PMN-PT single crystals, the largest piezoelectric coefficient in use), voltages within +-1e10 V (room for the
// +-1e9 V of an unlimited stroke, docs/adjustment.md), forces and moments up to 1e12 N (N m), pressures up to
// 1e9 Pa, temperature rises within +-1e4 K, gradients within +-1e6 K/m, absolute temperatures in (0, 1e4] K, the
// thermal model's conductance up to 1e7 W/(m^2 K), face heat capacity up to 1e7 J/(m^2 K) (a steel slab 3 m
// thick; at 1e300 the periodic transient never settled) and specific heat up to 1e6 J/(kg K) (a thousand times
// copper's, 250 times water's).
inline constexpr double kMaxD33 = 1e-7;                 // [m/V]
inline constexpr double kMaxVoltage = 1e10;             // [V]
inline constexpr double kMaxForce = 1e12;               // [N], [N m]
inline constexpr double kMaxPressure = 1e9;             // [Pa]
inline constexpr double kMaxTemperatureRise = 1e4;      // [K]
inline constexpr double kMaxGradient = 1e6;             // [K/m]
inline constexpr double kMaxTemperature = 1e4;          // [K]
inline constexpr double kMaxConductance = 1e7;          // [W/(m^2 K)]
inline constexpr double kMaxHeatCapacity = 1e7;         // [J/(m^2 K)]
inline constexpr double kMaxSpecificHeat = 1e6;         // [J/(kg K)]

void check_structure_spec(const StructureSpec& spec);
void check_structure_model(const StructureModel& model);

}  // namespace rtb::bodies
