//! The FMU interface of the flying yacht: every input, output and parameter, with unit, default
//! and provenance: Table 1 of paper 002 one parameter per value (`config::components` builds the
//! eleven components from them), and what the paper leaves out.
//!
//! Numbering (settled once, here and in `config::components`): appendage k of this FMU is row k of
//! `yacht_pid`'s gain matrices (49)-(51), so `f_foilk` drives `delta_foilk`. The rows' signs fix
//! where each one is: the pitch column (-, -, +, +) makes rows 1-2 one fore/aft group and 3-4 the
//! other, the roll column (+, -, +, -) rows 1, 3 one side. A nose-up error must lower the bow
//! foils' lift, so rows 1-2 are the bow pair; a starboard-down roll error must raise the starboard
//! lift, so rows 1, 3 are starboard. Hence foil1 = bow starboard, foil2 = bow port, foil3 = stern
//! starboard, foil4 = stern port: Table 1's "foil1,3" column (x = 9.68 m) are our foil1, foil2 and
//! its "foil2,4" column (x = 2.53 m) our foil3, foil4 (Table 1's own numbering, with foil1 and
//! foil3 at the same x, would turn the pitch column into roll: reading guide B.6). The rudders:
//! rud1 starboard, rud2 port.

use crate::variables::Variable;
use std::f64::consts::PI;

pub const DEG: f64 = PI / 180.0;
pub const KNOT: f64 = 1852.0 / 3600.0;

crate::variables! {
    // ---- inputs ------------------------------------------------------------------------------
    F_FOIL1 = Variable::real_input("f_foil1", 0.0).unit("N").describe("control force G_delta f_delta on foil 1 (bow, starboard), eq. (44): positive raises its incidence");
    F_FOIL2 = Variable::real_input("f_foil2", 0.0).unit("N").describe("control force on foil 2 (bow, port)");
    F_FOIL3 = Variable::real_input("f_foil3", 0.0).unit("N").describe("control force on foil 3 (stern, starboard)");
    F_FOIL4 = Variable::real_input("f_foil4", 0.0).unit("N").describe("control force on foil 4 (stern, port)");
    F_RUD1 = Variable::real_input("f_rud1", 0.0).unit("N").describe("control force on rudder 1 (starboard), eq. (44): positive turns its nose to starboard");
    F_RUD2 = Variable::real_input("f_rud2", 0.0).unit("N").describe("control force on rudder 2 (port)");
    THRUST = Variable::real_input("thrust", 0.0).unit("N").range(-1.0e6, 1.0e6).describe("total propeller thrust, split equally between the two propellers fixed to the rudders (eq. 4); used when thrust_mode = 0");
    CURRENT_X = Variable::real_input("current_x", 0.0).unit("m/s").range(-20.0, 20.0).describe("uniform current, earth frame x (towards north)");
    CURRENT_Y = Variable::real_input("current_y", 0.0).unit("m/s").range(-20.0, 20.0).describe("uniform current, earth frame y (towards east)");
    // ---- initial state -------------------------------------------------------------------------
    SPEED_START = Variable::real_parameter("speed_start", 40.0 * KNOT).unit("m/s").display("kn").range(0.0, 40.0).describe("initial forward speed (the path is level: body u = speed cos(theta), w = speed sin(theta))").source("paper 002 starts from V_min (about 20 kn, eq. 41) and sweeps 20-50 kn; default 40 kn, inside the validation range");
    THETA_START = Variable::real_parameter("theta_start", 0.1 * DEG).angle().range(-0.5, 0.5).describe("initial pitch (trim) angle").source("paper 002 section 6: X0 = [Vx, theta, zE] = [Vmin, 0.1 deg, -0.75 m]");
    Z_E_START = Variable::real_parameter("z_e_start", -0.75).unit("m").range(-5.0, 5.0).describe("initial height of the CG, earth z (down; negative above the still water)").source("paper 002 section 6: zE0 = -0.75 m");
    PHI_START = Variable::real_parameter("phi_start", 0.0).angle().range(-1.0, 1.0).describe("initial roll angle").source("paper 002 section 6: 0");
    PSI_START = Variable::real_parameter("psi_start", 0.0).angle().range(-7.0, 7.0).describe("initial heading (yaw) angle").source("paper 002 section 6: 0");
    X_START = Variable::real_parameter("x_start", 0.0).unit("m").range(-1.0e7, 1.0e7).describe("initial CG position x, earth frame").source("origin");
    START_TRIMMED = Variable::boolean_parameter("start_trimmed", false).describe("start at the open-loop steady state at speed_start in calm water (theta_start and z_e_start are then ignored): the steady curves of Fig. 5").source("option; the paper starts its time histories from X0 = [Vmin, 0.1 deg, -0.75 m]");
    Y_START = Variable::real_parameter("y_start", 0.0).unit("m").range(-1.0e7, 1.0e7).describe("initial CG position y, earth frame").source("origin");
    // ---- thrust and appendage schedule --------------------------------------------------------
    THRUST_MODE = Variable::integer_parameter("thrust_mode", 1).range(0.0, 2.0).describe("0: the thrust input; 1: the open-loop schedule, a constant thrust equal to the open-loop steady resistance at speed_start, so the open-loop yacht holds speed_start; 2: the cruise schedule, a constant thrust that holds speed_start at the cruise state (cruise_theta, cruise_z_e, the foils deflected to hold it), so a controller that reaches that state holds speed_start (both found at initialisation)").source("paper 002 section 5: the thrust Tmax is fixed during each evolution and follows a scheduled table of values according to the cruising speed; section 6.2: constant, chosen according to a desired cruising speed of 50 kn. Mode 1 for the open-loop curves (Fig. 5), mode 2 for a closed loop flown at a target");
    CRUISE_THETA = Variable::real_parameter("cruise_theta", 0.25 * DEG).angle().range(-0.3, 0.3).describe("pitch of the cruise state of thrust_mode 2").source("paper 002 section 6: the targets' trim 0.25 deg");
    CRUISE_Z_E = Variable::real_parameter("cruise_z_e", -1.2).unit("m").range(-3.0, 1.0).describe("height zE of the cruise state of thrust_mode 2").source("paper 002 section 6.1: calm-water target -1.20 m (section 6.2's rough-water target is -1.00 m)");
    LOCK_APPENDAGES = Variable::boolean_parameter("lock_appendages", false).describe("true: open loop (the paper's G_delta = -1), every appendage locked at its nominal incidence (55)-(56); false: the six deflections move by eq. (44) under the control inputs and the hydrodynamic load").source("paper 002 section 6.1: G_delta = -1 means the appendages are locked at their nominal incidences");
    LEGS_FOLLOW_FOILS = Variable::boolean_parameter("legs_follow_foils", true).describe("true: each J-foil (leg k and foil k) turns as one about its leading edge by delta_foilk; false: the legs stay at the nominal incidence (55) and only the foils turn").source("paper 002: Table 1 marks the legs' delta_alpha 'var.' like the foils', and section 2 controls 'the torque around the leading edge of four J-type foils' (the whole J); reading guide B.6 reads the legs as fixed, which leaves the controller little authority (the legs carry most of the lift at the target height)");
    LEG_LOAD_ON_HINGE = Variable::boolean_parameter("leg_load_on_hinge", false).describe("true: with legs_follow_foils, the load of eq. (44) on J-foil k is the normal force of leg k and foil k; false: of foil k alone, as eq. (44) writes it").source("paper 002 eq. (44): the load vector [Z_i, ..., Y_i] runs over the six appendages of the deflection vector (foil1-4, rud1-2), each Z_i, Y_i that component's own force (eq. 8) at its own AiFi; a leg is a component of its own (Table 1). Measured with the legs' load added (true): G_delta = 5e3 loses control at every speed, the paper finds it sufficient below 2 V_min");
    FOIL_TIPS_UP = Variable::boolean_parameter("foil_tips_up", true).describe("true: each foil slopes up and outwards from the outboard end of its leg, which slopes down and outwards from the keel (a J: the foils' dihedral of Table 1 taken with the opposite sense to the legs'); false: legs and foils both slope down and outwards").source("paper 002 Table 1 prints the dihedrals as +-21, +-32, +-27 deg without their sense; with the foils' tips up each leg's outboard end meets its foil's inboard end to 3.5 cm at both pairs (Table 1's yA, zA, B), with them down the foil starts 0.53 m above the leg's end; the text calls them J-type foils");
    IN_PLANE = Variable::boolean_parameter("in_plane", true).describe("motion in the plane of symmetry: nominal rudder angle 0; false: -2 deg (eq. 56)").source("paper 002 eq. (56)");
    NOMINAL_SWITCH_SPEED = Variable::real_parameter("nominal_switch_speed", 35.0 * KNOT).unit("m/s").display("kn").range(0.0, 100.0).describe("speed_start at and above which the foils' nominal incidence is 0 (else nominal_incidence_low), eq. (55)").source("paper 002 eq. (55): 35 kn");
    NOMINAL_INCIDENCE_LOW = Variable::real_parameter("nominal_incidence_low", 6.0 * DEG).angle().range(-0.3, 0.3).describe("the foils' and legs' nominal incidence below nominal_switch_speed, eq. (55)").source("paper 002 eq. (55): delta_alpha_max = 6 deg");
    RUDDER_NOMINAL_TURN = Variable::real_parameter("rudder_nominal_turn", -2.0 * DEG).angle().range(-0.3, 0.3).describe("nominal rudder angle when in_plane is false, eq. (56)").source("paper 002 eq. (56): -2 deg");
    // ---- Table 1 of paper 002, one column after another (rows in this order: config::table1_column) --
    L_HULL = Variable::real_parameter("l_hull", 15.0).unit("m").range(0.001, 100.0).describe("L of the hull: chord length along the local x").source("paper 002 Table 1, hull: 15 m");
    B_HULL = Variable::real_parameter("b_hull", 4.16).unit("m").range(0.001, 100.0).describe("B of the hull: span along the local y").source("paper 002 Table 1, hull: 4.16 m");
    H_HULL = Variable::real_parameter("h_hull", 2.09).unit("m").range(0.001, 100.0).describe("H of the hull: thickness along the local z").source("paper 002 Table 1, hull: 2.09 m");
    X_A_HULL = Variable::real_parameter("x_a_hull", 0.0).unit("m").range(-50.0, 50.0).describe("xA of the hull: x of the local origin (trailing edge, bottom face, mid-span) forward of the transom, frame A").source("paper 002 Table 1, hull: 0 m (the hull's frame is frame A)");
    Y_A_HULL = Variable::real_parameter("y_a_hull", 0.0).unit("m").range(-20.0, 20.0).describe("yA of the hull: y of the local origin to starboard, frame A (the port member at -yA)").source("paper 002 Table 1, hull: 0 m (the hull's frame is frame A)");
    Z_A_HULL = Variable::real_parameter("z_a_hull", 0.0).unit("m").range(-20.0, 20.0).describe("zA of the hull: z of the local origin below the keel, frame A").source("paper 002 Table 1, hull: 0 m (the hull's frame is frame A)");
    DIHEDRAL_HULL = Variable::real_parameter("dihedral_hull", 0.0).angle().range(-1.5, 1.5).describe("delta_phi of the hull: dihedral of the starboard member, starboard tip down positive (the port member mirrored; see foil_tips_up)").source("paper 002 Table 1, hull: 0 deg (the hull's frame is frame A)");
    CB_HULL = Variable::real_parameter("cb_hull", 0.75).unit("1").range(0.0, 1.0).describe("cb of the hull: block coefficient of the displaced volume").source("paper 002 Table 1, hull: 0.75");
    CX_HULL = Variable::real_parameter("cx_hull", 0.72).unit("1").range(0.0, 1.0).describe("cx of the hull: area coefficient of the B x H face").source("paper 002 Table 1, hull: 0.72");
    CY_HULL = Variable::real_parameter("cy_hull", 0.89).unit("1").range(0.0, 1.0).describe("cy of the hull: area coefficient of the L x H face").source("paper 002 Table 1, hull: 0.89");
    CZ_HULL = Variable::real_parameter("cz_hull", 0.47).unit("1").range(0.0, 1.0).describe("cz of the hull: area coefficient of the L x B face").source("paper 002 Table 1, hull: 0.47");
    CDX_HULL = Variable::real_parameter("cdx_hull", 0.75).unit("1").range(0.0, 10.0).describe("Cdx of the hull: form drag coefficient along x").source("paper 002 Table 1, hull: 0.75");
    CDY_HULL = Variable::real_parameter("cdy_hull", 1.11).unit("1").range(0.0, 10.0).describe("Cdy of the hull: form drag coefficient along y").source("paper 002 Table 1, hull: 1.11");
    CDZ_HULL = Variable::real_parameter("cdz_hull", 1.23).unit("1").range(0.0, 10.0).describe("Cdz of the hull: form drag coefficient along z").source("paper 002 Table 1, hull: 1.23");
    ALPHA0_HULL = Variable::real_parameter("alpha0_hull", 0.0).angle().range(-0.5, 0.5).describe("alpha0 of the hull: zero-lift angle (Table 1 prints the unit as (-), the values are degrees)").source("paper 002 Table 1, hull: 0 deg (the hull's frame is frame A)");
    L_LEG_BOW = Variable::real_parameter("l_leg_bow", 0.52).unit("m").range(0.001, 100.0).describe("L of the bow legs (Table 1's leg1,3; our leg1, leg2): chord length along the local x").source("paper 002 Table 1, leg1,3: 0.52 m");
    B_LEG_BOW = Variable::real_parameter("b_leg_bow", 1.49).unit("m").range(0.001, 100.0).describe("B of the bow legs (Table 1's leg1,3; our leg1, leg2): span along the local y").source("paper 002 Table 1, leg1,3: 1.49 m");
    H_LEG_BOW = Variable::real_parameter("h_leg_bow", 0.06).unit("m").range(0.001, 100.0).describe("H of the bow legs (Table 1's leg1,3; our leg1, leg2): thickness along the local z").source("paper 002 Table 1, leg1,3: 0.06 m");
    X_A_LEG_BOW = Variable::real_parameter("x_a_leg_bow", 9.68).unit("m").range(-50.0, 50.0).describe("xA of the bow legs (Table 1's leg1,3; our leg1, leg2): x of the local origin (trailing edge, bottom face, mid-span) forward of the transom, frame A").source("paper 002 Table 1, leg1,3: 9.68 m");
    Y_A_LEG_BOW = Variable::real_parameter("y_a_leg_bow", 0.74).unit("m").range(-20.0, 20.0).describe("yA of the bow legs (Table 1's leg1,3; our leg1, leg2): y of the local origin to starboard, frame A (the port member at -yA)").source("paper 002 Table 1, leg1,3: 0.74 m");
    Z_A_LEG_BOW = Variable::real_parameter("z_a_leg_bow", 0.3).unit("m").range(-20.0, 20.0).describe("zA of the bow legs (Table 1's leg1,3; our leg1, leg2): z of the local origin below the keel, frame A").source("paper 002 Table 1, leg1,3: 0.3 m");
    DIHEDRAL_LEG_BOW = Variable::real_parameter("dihedral_leg_bow", 21.0 * DEG).angle().range(-1.5, 1.5).describe("delta_phi of the bow legs (Table 1's leg1,3; our leg1, leg2): dihedral of the starboard member, starboard tip down positive (the port member mirrored; see foil_tips_up)").source("paper 002 Table 1, leg1,3: 21 deg");
    CB_LEG_BOW = Variable::real_parameter("cb_leg_bow", 0.65).unit("1").range(0.0, 1.0).describe("cb of the bow legs (Table 1's leg1,3; our leg1, leg2): block coefficient of the displaced volume").source("paper 002 Table 1, leg1,3: 0.65");
    CX_LEG_BOW = Variable::real_parameter("cx_leg_bow", 1.0).unit("1").range(0.0, 1.0).describe("cx of the bow legs (Table 1's leg1,3; our leg1, leg2): area coefficient of the B x H face").source("paper 002 Table 1, leg1,3: 1");
    CY_LEG_BOW = Variable::real_parameter("cy_leg_bow", 0.64).unit("1").range(0.0, 1.0).describe("cy of the bow legs (Table 1's leg1,3; our leg1, leg2): area coefficient of the L x H face").source("paper 002 Table 1, leg1,3: 0.64");
    CZ_LEG_BOW = Variable::real_parameter("cz_leg_bow", 1.0).unit("1").range(0.0, 1.0).describe("cz of the bow legs (Table 1's leg1,3; our leg1, leg2): area coefficient of the L x B face").source("paper 002 Table 1, leg1,3: 1");
    CDX_LEG_BOW = Variable::real_parameter("cdx_leg_bow", 0.1).unit("1").range(0.0, 10.0).describe("Cdx of the bow legs (Table 1's leg1,3; our leg1, leg2): form drag coefficient along x").source("paper 002 Table 1, leg1,3: 0.1");
    CDY_LEG_BOW = Variable::real_parameter("cdy_leg_bow", 0.86).unit("1").range(0.0, 10.0).describe("Cdy of the bow legs (Table 1's leg1,3; our leg1, leg2): form drag coefficient along y").source("paper 002 Table 1, leg1,3: 0.86");
    CDZ_LEG_BOW = Variable::real_parameter("cdz_leg_bow", 1.15).unit("1").range(0.0, 10.0).describe("Cdz of the bow legs (Table 1's leg1,3; our leg1, leg2): form drag coefficient along z").source("paper 002 Table 1, leg1,3: 1.15");
    ALPHA0_LEG_BOW = Variable::real_parameter("alpha0_leg_bow", -4.0 * DEG).angle().range(-0.5, 0.5).describe("alpha0 of the bow legs (Table 1's leg1,3; our leg1, leg2): zero-lift angle (Table 1 prints the unit as (-), the values are degrees)").source("paper 002 Table 1, leg1,3: -4 deg");
    L_FOIL_BOW = Variable::real_parameter("l_foil_bow", 0.52).unit("m").range(0.001, 100.0).describe("L of the bow foils (Table 1's foil1,3; our foil1, foil2): chord length along the local x").source("paper 002 Table 1, foil1,3: 0.52 m");
    B_FOIL_BOW = Variable::real_parameter("b_foil_bow", 1.0).unit("m").range(0.001, 100.0).describe("B of the bow foils (Table 1's foil1,3; our foil1, foil2): span along the local y").source("paper 002 Table 1, foil1,3: 1 m");
    H_FOIL_BOW = Variable::real_parameter("h_foil_bow", 0.06).unit("m").range(0.001, 100.0).describe("H of the bow foils (Table 1's foil1,3; our foil1, foil2): thickness along the local z").source("paper 002 Table 1, foil1,3: 0.06 m");
    X_A_FOIL_BOW = Variable::real_parameter("x_a_foil_bow", 9.68).unit("m").range(-50.0, 50.0).describe("xA of the bow foils (Table 1's foil1,3; our foil1, foil2): x of the local origin (trailing edge, bottom face, mid-span) forward of the transom, frame A").source("paper 002 Table 1, foil1,3: 9.68 m");
    Y_A_FOIL_BOW = Variable::real_parameter("y_a_foil_bow", 1.89).unit("m").range(-20.0, 20.0).describe("yA of the bow foils (Table 1's foil1,3; our foil1, foil2): y of the local origin to starboard, frame A (the port member at -yA)").source("paper 002 Table 1, foil1,3: 1.89 m");
    Z_A_FOIL_BOW = Variable::real_parameter("z_a_foil_bow", 0.27).unit("m").range(-20.0, 20.0).describe("zA of the bow foils (Table 1's foil1,3; our foil1, foil2): z of the local origin below the keel, frame A").source("paper 002 Table 1, foil1,3: 0.27 m");
    DIHEDRAL_FOIL_BOW = Variable::real_parameter("dihedral_foil_bow", 32.0 * DEG).angle().range(-1.5, 1.5).describe("delta_phi of the bow foils (Table 1's foil1,3; our foil1, foil2): dihedral of the starboard member, starboard tip down positive (the port member mirrored; see foil_tips_up)").source("paper 002 Table 1, foil1,3: 32 deg");
    CB_FOIL_BOW = Variable::real_parameter("cb_foil_bow", 0.65).unit("1").range(0.0, 1.0).describe("cb of the bow foils (Table 1's foil1,3; our foil1, foil2): block coefficient of the displaced volume").source("paper 002 Table 1, foil1,3: 0.65");
    CX_FOIL_BOW = Variable::real_parameter("cx_foil_bow", 1.0).unit("1").range(0.0, 1.0).describe("cx of the bow foils (Table 1's foil1,3; our foil1, foil2): area coefficient of the B x H face").source("paper 002 Table 1, foil1,3: 1");
    CY_FOIL_BOW = Variable::real_parameter("cy_foil_bow", 0.64).unit("1").range(0.0, 1.0).describe("cy of the bow foils (Table 1's foil1,3; our foil1, foil2): area coefficient of the L x H face").source("paper 002 Table 1, foil1,3: 0.64");
    CZ_FOIL_BOW = Variable::real_parameter("cz_foil_bow", 1.0).unit("1").range(0.0, 1.0).describe("cz of the bow foils (Table 1's foil1,3; our foil1, foil2): area coefficient of the L x B face").source("paper 002 Table 1, foil1,3: 1");
    CDX_FOIL_BOW = Variable::real_parameter("cdx_foil_bow", 0.1).unit("1").range(0.0, 10.0).describe("Cdx of the bow foils (Table 1's foil1,3; our foil1, foil2): form drag coefficient along x").source("paper 002 Table 1, foil1,3: 0.1");
    CDY_FOIL_BOW = Variable::real_parameter("cdy_foil_bow", 0.86).unit("1").range(0.0, 10.0).describe("Cdy of the bow foils (Table 1's foil1,3; our foil1, foil2): form drag coefficient along y").source("paper 002 Table 1, foil1,3: 0.86");
    CDZ_FOIL_BOW = Variable::real_parameter("cdz_foil_bow", 1.15).unit("1").range(0.0, 10.0).describe("Cdz of the bow foils (Table 1's foil1,3; our foil1, foil2): form drag coefficient along z").source("paper 002 Table 1, foil1,3: 1.15");
    ALPHA0_FOIL_BOW = Variable::real_parameter("alpha0_foil_bow", -4.0 * DEG).angle().range(-0.5, 0.5).describe("alpha0 of the bow foils (Table 1's foil1,3; our foil1, foil2): zero-lift angle (Table 1 prints the unit as (-), the values are degrees)").source("paper 002 Table 1, foil1,3: -4 deg");
    L_LEG_STERN = Variable::real_parameter("l_leg_stern", 0.52).unit("m").range(0.001, 100.0).describe("L of the stern legs (Table 1's leg2,4; our leg3, leg4): chord length along the local x").source("paper 002 Table 1, leg2,4: 0.52 m");
    B_LEG_STERN = Variable::real_parameter("b_leg_stern", 1.8).unit("m").range(0.001, 100.0).describe("B of the stern legs (Table 1's leg2,4; our leg3, leg4): span along the local y").source("paper 002 Table 1, leg2,4: 1.8 m");
    H_LEG_STERN = Variable::real_parameter("h_leg_stern", 0.06).unit("m").range(0.001, 100.0).describe("H of the stern legs (Table 1's leg2,4; our leg3, leg4): thickness along the local z").source("paper 002 Table 1, leg2,4: 0.06 m");
    X_A_LEG_STERN = Variable::real_parameter("x_a_leg_stern", 2.53).unit("m").range(-50.0, 50.0).describe("xA of the stern legs (Table 1's leg2,4; our leg3, leg4): x of the local origin (trailing edge, bottom face, mid-span) forward of the transom, frame A").source("paper 002 Table 1, leg2,4: 2.53 m");
    Y_A_LEG_STERN = Variable::real_parameter("y_a_leg_stern", 0.86).unit("m").range(-20.0, 20.0).describe("yA of the stern legs (Table 1's leg2,4; our leg3, leg4): y of the local origin to starboard, frame A (the port member at -yA)").source("paper 002 Table 1, leg2,4: 0.86 m");
    Z_A_LEG_STERN = Variable::real_parameter("z_a_leg_stern", 0.18).unit("m").range(-20.0, 20.0).describe("zA of the stern legs (Table 1's leg2,4; our leg3, leg4): z of the local origin below the keel, frame A").source("paper 002 Table 1, leg2,4: 0.18 m");
    DIHEDRAL_LEG_STERN = Variable::real_parameter("dihedral_leg_stern", 21.0 * DEG).angle().range(-1.5, 1.5).describe("delta_phi of the stern legs (Table 1's leg2,4; our leg3, leg4): dihedral of the starboard member, starboard tip down positive (the port member mirrored; see foil_tips_up)").source("paper 002 Table 1, leg2,4: 21 deg");
    CB_LEG_STERN = Variable::real_parameter("cb_leg_stern", 0.65).unit("1").range(0.0, 1.0).describe("cb of the stern legs (Table 1's leg2,4; our leg3, leg4): block coefficient of the displaced volume").source("paper 002 Table 1, leg2,4: 0.65");
    CX_LEG_STERN = Variable::real_parameter("cx_leg_stern", 1.0).unit("1").range(0.0, 1.0).describe("cx of the stern legs (Table 1's leg2,4; our leg3, leg4): area coefficient of the B x H face").source("paper 002 Table 1, leg2,4: 1");
    CY_LEG_STERN = Variable::real_parameter("cy_leg_stern", 0.64).unit("1").range(0.0, 1.0).describe("cy of the stern legs (Table 1's leg2,4; our leg3, leg4): area coefficient of the L x H face").source("paper 002 Table 1, leg2,4: 0.64");
    CZ_LEG_STERN = Variable::real_parameter("cz_leg_stern", 1.0).unit("1").range(0.0, 1.0).describe("cz of the stern legs (Table 1's leg2,4; our leg3, leg4): area coefficient of the L x B face").source("paper 002 Table 1, leg2,4: 1");
    CDX_LEG_STERN = Variable::real_parameter("cdx_leg_stern", 0.1).unit("1").range(0.0, 10.0).describe("Cdx of the stern legs (Table 1's leg2,4; our leg3, leg4): form drag coefficient along x").source("paper 002 Table 1, leg2,4: 0.1");
    CDY_LEG_STERN = Variable::real_parameter("cdy_leg_stern", 0.86).unit("1").range(0.0, 10.0).describe("Cdy of the stern legs (Table 1's leg2,4; our leg3, leg4): form drag coefficient along y").source("paper 002 Table 1, leg2,4: 0.86");
    CDZ_LEG_STERN = Variable::real_parameter("cdz_leg_stern", 1.15).unit("1").range(0.0, 10.0).describe("Cdz of the stern legs (Table 1's leg2,4; our leg3, leg4): form drag coefficient along z").source("paper 002 Table 1, leg2,4: 1.15");
    ALPHA0_LEG_STERN = Variable::real_parameter("alpha0_leg_stern", -4.0 * DEG).angle().range(-0.5, 0.5).describe("alpha0 of the stern legs (Table 1's leg2,4; our leg3, leg4): zero-lift angle (Table 1 prints the unit as (-), the values are degrees)").source("paper 002 Table 1, leg2,4: -4 deg");
    L_FOIL_STERN = Variable::real_parameter("l_foil_stern", 0.52).unit("m").range(0.001, 100.0).describe("L of the stern foils (Table 1's foil2,4; our foil3, foil4): chord length along the local x").source("paper 002 Table 1, foil2,4: 0.52 m");
    B_FOIL_STERN = Variable::real_parameter("b_foil_stern", 1.0).unit("m").range(0.001, 100.0).describe("B of the stern foils (Table 1's foil2,4; our foil3, foil4): span along the local y").source("paper 002 Table 1, foil2,4: 1 m");
    H_FOIL_STERN = Variable::real_parameter("h_foil_stern", 0.06).unit("m").range(0.001, 100.0).describe("H of the stern foils (Table 1's foil2,4; our foil3, foil4): thickness along the local z").source("paper 002 Table 1, foil2,4: 0.06 m");
    X_A_FOIL_STERN = Variable::real_parameter("x_a_foil_stern", 2.53).unit("m").range(-50.0, 50.0).describe("xA of the stern foils (Table 1's foil2,4; our foil3, foil4): x of the local origin (trailing edge, bottom face, mid-span) forward of the transom, frame A").source("paper 002 Table 1, foil2,4: 2.53 m");
    Y_A_FOIL_STERN = Variable::real_parameter("y_a_foil_stern", 2.15).unit("m").range(-20.0, 20.0).describe("yA of the stern foils (Table 1's foil2,4; our foil3, foil4): y of the local origin to starboard, frame A (the port member at -yA)").source("paper 002 Table 1, foil2,4: 2.15 m");
    Z_A_FOIL_STERN = Variable::real_parameter("z_a_foil_stern", 0.31).unit("m").range(-20.0, 20.0).describe("zA of the stern foils (Table 1's foil2,4; our foil3, foil4): z of the local origin below the keel, frame A").source("paper 002 Table 1, foil2,4: 0.31 m");
    DIHEDRAL_FOIL_STERN = Variable::real_parameter("dihedral_foil_stern", 27.0 * DEG).angle().range(-1.5, 1.5).describe("delta_phi of the stern foils (Table 1's foil2,4; our foil3, foil4): dihedral of the starboard member, starboard tip down positive (the port member mirrored; see foil_tips_up)").source("paper 002 Table 1, foil2,4: 27 deg");
    CB_FOIL_STERN = Variable::real_parameter("cb_foil_stern", 0.65).unit("1").range(0.0, 1.0).describe("cb of the stern foils (Table 1's foil2,4; our foil3, foil4): block coefficient of the displaced volume").source("paper 002 Table 1, foil2,4: 0.65");
    CX_FOIL_STERN = Variable::real_parameter("cx_foil_stern", 1.0).unit("1").range(0.0, 1.0).describe("cx of the stern foils (Table 1's foil2,4; our foil3, foil4): area coefficient of the B x H face").source("paper 002 Table 1, foil2,4: 1");
    CY_FOIL_STERN = Variable::real_parameter("cy_foil_stern", 0.64).unit("1").range(0.0, 1.0).describe("cy of the stern foils (Table 1's foil2,4; our foil3, foil4): area coefficient of the L x H face").source("paper 002 Table 1, foil2,4: 0.64");
    CZ_FOIL_STERN = Variable::real_parameter("cz_foil_stern", 1.0).unit("1").range(0.0, 1.0).describe("cz of the stern foils (Table 1's foil2,4; our foil3, foil4): area coefficient of the L x B face").source("paper 002 Table 1, foil2,4: 1");
    CDX_FOIL_STERN = Variable::real_parameter("cdx_foil_stern", 0.1).unit("1").range(0.0, 10.0).describe("Cdx of the stern foils (Table 1's foil2,4; our foil3, foil4): form drag coefficient along x").source("paper 002 Table 1, foil2,4: 0.1");
    CDY_FOIL_STERN = Variable::real_parameter("cdy_foil_stern", 0.86).unit("1").range(0.0, 10.0).describe("Cdy of the stern foils (Table 1's foil2,4; our foil3, foil4): form drag coefficient along y").source("paper 002 Table 1, foil2,4: 0.86");
    CDZ_FOIL_STERN = Variable::real_parameter("cdz_foil_stern", 1.15).unit("1").range(0.0, 10.0).describe("Cdz of the stern foils (Table 1's foil2,4; our foil3, foil4): form drag coefficient along z").source("paper 002 Table 1, foil2,4: 1.15");
    ALPHA0_FOIL_STERN = Variable::real_parameter("alpha0_foil_stern", -4.0 * DEG).angle().range(-0.5, 0.5).describe("alpha0 of the stern foils (Table 1's foil2,4; our foil3, foil4): zero-lift angle (Table 1 prints the unit as (-), the values are degrees)").source("paper 002 Table 1, foil2,4: -4 deg");
    L_RUDDER = Variable::real_parameter("l_rudder", 0.65).unit("m").range(0.001, 100.0).describe("L of the rudders (rud1,2): chord length along the local x").source("paper 002 Table 1, rud1,2: 0.65 m");
    B_RUDDER = Variable::real_parameter("b_rudder", 0.08).unit("m").range(0.001, 100.0).describe("B of the rudders (rud1,2): span along the local y").source("paper 002 Table 1, rud1,2: 0.08 m");
    H_RUDDER = Variable::real_parameter("h_rudder", 0.83).unit("m").range(0.001, 100.0).describe("H of the rudders (rud1,2): thickness along the local z").source("paper 002 Table 1, rud1,2: 0.83 m");
    X_A_RUDDER = Variable::real_parameter("x_a_rudder", 0.65).unit("m").range(-50.0, 50.0).describe("xA of the rudders (rud1,2): x of the local origin (trailing edge, bottom face, mid-span) forward of the transom, frame A").source("paper 002 Table 1, rud1,2: 0.65 m");
    Y_A_RUDDER = Variable::real_parameter("y_a_rudder", 1.2).unit("m").range(-20.0, 20.0).describe("yA of the rudders (rud1,2): y of the local origin to starboard, frame A (the port member at -yA)").source("paper 002 Table 1, rud1,2: 1.2 m");
    Z_A_RUDDER = Variable::real_parameter("z_a_rudder", 0.49).unit("m").range(-20.0, 20.0).describe("zA of the rudders (rud1,2): z of the local origin below the keel, frame A").source("paper 002 Table 1, rud1,2: 0.49 m");
    DIHEDRAL_RUDDER = Variable::real_parameter("dihedral_rudder", 0.0).angle().range(-1.5, 1.5).describe("delta_phi of the rudders (rud1,2): dihedral of the starboard member, starboard tip down positive (the port member mirrored; see foil_tips_up)").source("paper 002 Table 1, rud1,2: 0 deg");
    CB_RUDDER = Variable::real_parameter("cb_rudder", 0.65).unit("1").range(0.0, 1.0).describe("cb of the rudders (rud1,2): block coefficient of the displaced volume").source("paper 002 Table 1, rud1,2: 0.65");
    CX_RUDDER = Variable::real_parameter("cx_rudder", 1.0).unit("1").range(0.0, 1.0).describe("cx of the rudders (rud1,2): area coefficient of the B x H face").source("paper 002 Table 1, rud1,2: 1");
    CY_RUDDER = Variable::real_parameter("cy_rudder", 1.0).unit("1").range(0.0, 1.0).describe("cy of the rudders (rud1,2): area coefficient of the L x H face").source("paper 002 Table 1, rud1,2: 1");
    CZ_RUDDER = Variable::real_parameter("cz_rudder", 0.64).unit("1").range(0.0, 1.0).describe("cz of the rudders (rud1,2): area coefficient of the L x B face").source("paper 002 Table 1, rud1,2: 0.64");
    CDX_RUDDER = Variable::real_parameter("cdx_rudder", 0.48).unit("1").range(0.0, 10.0).describe("Cdx of the rudders (rud1,2): form drag coefficient along x").source("paper 002 Table 1, rud1,2: 0.48");
    CDY_RUDDER = Variable::real_parameter("cdy_rudder", 1.15).unit("1").range(0.0, 10.0).describe("Cdy of the rudders (rud1,2): form drag coefficient along y").source("paper 002 Table 1, rud1,2: 1.15");
    CDZ_RUDDER = Variable::real_parameter("cdz_rudder", 0.86).unit("1").range(0.0, 10.0).describe("Cdz of the rudders (rud1,2): form drag coefficient along z").source("paper 002 Table 1, rud1,2: 0.86");
    ALPHA0_RUDDER = Variable::real_parameter("alpha0_rudder", 0.0).angle().range(-0.5, 0.5).describe("alpha0 of the rudders (rud1,2): zero-lift angle (Table 1 prints the unit as (-), the values are degrees)").source("paper 002 Table 1, rud1,2: 0 deg");
    // ---- appendage subsystems, eqs. (42)-(44) ---------------------------------------------------
    DELTA_MAX = Variable::real_tunable("delta_max", 12.0 * DEG).angle().range(0.0, 1.5).describe("deflection limit, eqs. (42)-(43) (tunable: an actuator limit a scenario may change between steps; v_min follows it)").source("paper 002 section 5: 12 deg for NACA 4412 / 0012");
    FOIL_MASS = Variable::real_parameter("foil_mass", 125.0).unit("kg").min(1.0e-3).describe("m of each foil's deflection subsystem, eq. (44)").source("paper 002 Table 1: m of foil1-4");
    RUDDER_MASS = Variable::real_parameter("rudder_mass", 250.0).unit("kg").min(1.0e-3).describe("m of each rudder's deflection subsystem").source("paper 002 Table 1: m of rud1,2");
    APPENDAGE_DAMPING = Variable::real_parameter("appendage_damping", 2.5e6).unit("N.s/m").min(0.0).describe("c of every deflection subsystem, eq. (44)").source("paper 002 Table 1: c = 2.5e6 N/m/s");
    APPENDAGE_STIFFNESS = Variable::real_parameter("appendage_stiffness", 0.0).unit("N/m").min(0.0).describe("k of every deflection subsystem, eq. (44)").source("paper 002 Table 1: k = 0");
    STOP_STIFFNESS = Variable::real_parameter("stop_stiffness", 1.0e10).unit("N/m").min(0.0).describe("stiffness of the end stop at +-delta_max that realises the clip (42)-(43) in a continuous state: beyond the limit a spring pushes the deflection back (the outputs are clipped exactly)").source("estimated: 1e10 N/m holds a 1e6 N push within 0.02 deg of the limit, time constant c/k_stop = 2.5e-4 s (stiff, for the Rosenbrock solver)");
    // ---- mass properties (estimated) ------------------------------------------------------------
    MASS = Variable::real_parameter("mass", 10000.0).unit("kg").min(1.0).describe("total mass m, eqs. (1), (5)").source("paper 002 Table 1: hull 8500 + 8 x 125 + 2 x 250 = 10000 kg (reading guide B.1)");
    LCG = Variable::real_parameter("lcg", 5.6).unit("m").range(0.0, 15.0).describe("CG forward of the transom, frame A (AG x, eq. 13)").source("estimated, not in the paper: between the foil pairs (9.68 / 2.53 m), a little aft of the reading guide's 6 m (B.8); not tuned: the open-loop trim at 40 kn is then 0.93 deg");
    BCG = Variable::real_parameter("bcg", 0.0).unit("m").range(-2.0, 2.0).describe("CG to starboard of the centre plane (AG y)").source("symmetric yacht");
    HCG = Variable::real_parameter("hcg", -1.0).unit("m").range(-3.0, 1.0).describe("CG height in frame A (AG z, down; negative above the keel)").source("estimated, not in the paper: half the hull depth 2.09 m (reading guide B.8)");
    IXX = Variable::real_parameter("ixx", 27689.0).unit("kg.m2").min(1.0).describe("roll moment of inertia about the CG").source("estimated: m (0.40 B)^2 with B = 4.16 m, a typical motor-yacht roll radius of gyration (reading guide B.8)");
    IYY = Variable::real_parameter("iyy", 140625.0).unit("kg.m2").min(1.0).describe("pitch moment of inertia about the CG").source("estimated: m (0.25 L)^2 with L = 15 m (reading guide B.8)");
    IZZ = Variable::real_parameter("izz", 152100.0).unit("kg.m2").min(1.0).describe("yaw moment of inertia about the CG").source("estimated: m (0.26 L)^2 (reading guide B.8)");
    // ---- media and hydrodynamics ---------------------------------------------------------------
    RHO_WATER = Variable::real_parameter("rho_water", 1025.0).unit("kg/m3").range(900.0, 1100.0).describe("sea water density").source("sea water at 15 C (ITTC 2011 fresh/sea water tables: 1025.9)");
    MU_WATER = Variable::real_parameter("mu_water", 1.22e-3).unit("Pa.s").range(1.0e-4, 1.0e-2).describe("sea water dynamic viscosity").source("sea water at 15 C (ITTC 2011: 1.22e-3)");
    RHO_AIR = Variable::real_parameter("rho_air", 1.225).unit("kg/m3").range(0.5, 2.0).describe("air density").source("ISA sea level");
    MU_AIR = Variable::real_parameter("mu_air", 1.79e-5).unit("Pa.s").range(1.0e-6, 1.0e-4).describe("air dynamic viscosity").source("ISA sea level");
    XI_FOIL = Variable::real_parameter("xi_foil", 1.5).unit("1").range(0.0, 10.0).describe("3-D and free-surface factor xi of the legs and foils, eq. (21)").source("paper 002 Table 1: 1.50 (the paper chose it to match its CFD)");
    XI_RUDDER = Variable::real_parameter("xi_rudder", 0.5).unit("1").range(0.0, 10.0).describe("xi of the rudders, eq. (21)").source("paper 002 Table 1: 0.50");
    ALPHA_STALL = Variable::real_parameter("alpha_stall", 15.0 * DEG).angle().range(0.01, 1.5).describe("end of the linear lift range: the lift coefficient of eq. (21) is held beyond +-alpha_stall").source("estimated: NACA 4412 and 0012 stall near 15-16 deg at Re 3e6-9e6 (Abbott and von Doenhoff 1959); the paper's lift (21) is linear and the angles stay below it in the paper's cases");
    CP_FOIL_FRACTION = Variable::real_parameter("deflection_arm_fraction", 0.75).unit("1").range(0.05, 1.0).describe("r_delta of eq. (44) as a fraction of each appendage's chord, measured from its trailing edge").source("paper 002 section 3: for thin sections the application point is about 0.75 L from the trailing edge");
    ZF_FRACTION = Variable::real_parameter("z_f_fraction", 0.5).unit("1").range(0.0, 1.0).describe("height of the application point AF_i above the bottom face, as a fraction of H_i").source("estimated: mid-thickness (reading guide B.8: z_F = -H/2)");
    // ---- waves (the same names and defaults as the ocean FMU) -------------------------------------
    WAVE_MODEL = Variable::integer_parameter("wave_model", 0).range(0.0, 3.0).describe("waves: 0 none, 1 regular Airy wave, 2 JONSWAP, 3 Pierson-Moskowitz (long-crested), as in the ocean FMU").source("default calm water (paper 002 section 6.1)");
    WAVE_AMPLITUDE = Variable::real_parameter("wave_amplitude", 0.25).unit("m").range(0.0, 50.0).describe("amplitude of the regular wave").source("paper 002, rough-water case: amplitude 25 cm");
    WAVE_PERIOD = Variable::real_parameter("wave_period", 11.42).unit("s").range(0.1, 100.0).describe("period of the regular wave").source("derived from paper 002: wavelength 15 x (xA foil1 - xA foil2) = 107.25 m at depth 10 m gives 11.42 s");
    WAVE_DIRECTION = Variable::real_parameter("wave_direction", 0.0).angle().range(-2.0 * PI, 2.0 * PI).describe("direction the waves travel towards, from +x towards +y; the paper's phase (+omega t, reading guide B.5) is 180 deg").source("default along +x, as in the ocean FMU");
    WATER_DEPTH = Variable::real_parameter("water_depth", 10.0).unit("m").range(0.01, 1.0e5).describe("water depth").source("paper 002, rough-water case: 10 m");
    HS = Variable::real_parameter("hs", 1.0).unit("m").range(1.0e-3, 30.0).describe("significant wave height of the irregular sea").source("as the ocean FMU");
    TP = Variable::real_parameter("tp", 8.0).unit("s").range(0.5, 30.0).describe("peak period of the irregular sea").source("as the ocean FMU");
    GAMMA = Variable::real_parameter("gamma", 3.3).unit("1").range(1.0, 20.0).describe("JONSWAP peak enhancement factor").source("as the ocean FMU");
    WAVE_COMPONENTS = Variable::integer_parameter("wave_components", 200).range(1.0, 10000.0).describe("number of harmonic components of the irregular sea").source("as the ocean FMU");
    WAVE_SEED = Variable::integer_parameter("wave_seed", 1).range(0.0, 2147483647.0).describe("random seed of the irregular sea: same seed, same sea as the ocean FMU").source("as the ocean FMU");
    // ---- solver ----------------------------------------------------------------------------------
    INTEGRATOR = Variable::integer_parameter("integrator", 3).range(0.0, 3.0).describe("0 Rosenbrock 2(3) keeping its Jacobian while steps succeed, 1 Dormand-Prince 5(4), 2 Rosenbrock 2(3) with a fresh Jacobian every step (the default before issue 11), 3 the Rosenbrock W-method ROS34PW2 (order 3(2), keeping its Jacobian while steps succeed; the default: at the same rtol and atol its largest errors in zE, theta, phi, speed and the deflections are 1.3 to 16 times smaller than those of 2 in the 25 s closed loops at 40 kn (G_delta 5e3, 5e4) and in 10 s of the rough-water case, for 19 to 49 % less CPU, and a third of its CPU in the soak; examples/flying_yacht_integrators, README)").source("the appendage subsystems are stiff: an implicit method; the method measured against Dormand-Prince at rtol 1e-10");
    ATOL = Variable::real_parameter("atol", 1.0e-6).unit("1").range(1.0e-15, 1.0).describe("absolute tolerance of the integrator, times each state's tolerance scale: atol x 100 for x and y (m) and for the deflection rates (rad/s), x 1 for the rest (m/s, rad/s, m, rad)").source("estimated: 1e-6 of each state's typical magnitude");
    RTOL = Variable::real_parameter("rtol", 1.0e-4).unit("1").range(1.0e-12, 0.1).describe("relative tolerance of the integrator").source("estimated: the 25 s closed loop at 40 kn, G_delta = 5e4, ends the same to 4 digits at 1e-3, 1e-4 and 1e-5 (absolute tolerance 1e-6)");
    // ---- calculated parameters ------------------------------------------------------------------
    WAVE_LENGTH = Variable::real_calculated("wave_length").unit("m").describe("wavelength from the dispersion relation at water_depth (of tp for the irregular seas)");
    THRUST_SCHEDULED = Variable::real_calculated("thrust_scheduled").unit("N").describe("the thrust of thrust_mode 1 (the open-loop steady resistance at speed_start) or 2 (the resistance at the cruise state); 0 for thrust_mode 0");
    TRIM_Z_E = Variable::real_calculated("trim_z_e").unit("m").describe("zE of the open-loop steady state at speed_start (thrust_mode 1 or start_trimmed; else 0)");
    TRIM_THETA = Variable::real_calculated("trim_theta").angle().describe("pitch of the open-loop steady state at speed_start");
    NOMINAL_FOIL = Variable::real_calculated("nominal_incidence_foil").angle().describe("the foils' and legs' nominal incidence at speed_start, eq. (55)");
    NOMINAL_RUDDER = Variable::real_calculated("nominal_rudder").angle().describe("the rudders' nominal angle, eq. (56)");
    // ---- outputs ---------------------------------------------------------------------------------
    X = Variable::real_output("x").unit("m").describe("CG position x, earth frame (north)");
    Y = Variable::real_output("y").unit("m").describe("CG position y, earth frame (east)");
    Z_E = Variable::real_output("z_e").unit("m").describe("CG height zE, earth frame, down (negative above the still water)");
    PHI = Variable::real_output("phi").angle().describe("roll angle phi_B");
    THETA = Variable::real_output("theta").angle().describe("pitch (trim) angle theta_B, nose up positive");
    PSI = Variable::real_output("psi").angle().describe("yaw (heading) angle psi_B");
    U = Variable::real_output("u").unit("m/s").display("kn").describe("body velocity, x (forward)");
    V = Variable::real_output("v").unit("m/s").display("kn").describe("body velocity, y (starboard)");
    W = Variable::real_output("w").unit("m/s").display("kn").describe("body velocity, z (down)");
    P = Variable::real_output("p").unit("rad/s").display("deg/s").describe("roll rate");
    Q = Variable::real_output("q").unit("rad/s").display("deg/s").describe("pitch rate");
    R = Variable::real_output("r").unit("rad/s").display("deg/s").describe("yaw rate");
    SPEED = Variable::real_output("speed").unit("m/s").display("kn").describe("speed over ground |V|");
    DELTA_FOIL1 = Variable::real_output("delta_foil1").angle().describe("incidence delta_alpha of foil 1 (bow starboard), clipped at delta_max (42)-(43)");
    DELTA_FOIL2 = Variable::real_output("delta_foil2").angle().describe("incidence of foil 2 (bow port)");
    DELTA_FOIL3 = Variable::real_output("delta_foil3").angle().describe("incidence of foil 3 (stern starboard)");
    DELTA_FOIL4 = Variable::real_output("delta_foil4").angle().describe("incidence of foil 4 (stern port)");
    DELTA_RUD1 = Variable::real_output("delta_rud1").angle().describe("angle delta_beta of rudder 1 (starboard), nose to starboard positive");
    DELTA_RUD2 = Variable::real_output("delta_rud2").angle().describe("angle of rudder 2 (port)");
    RESISTANCE = Variable::real_output("resistance").unit("N").describe("total hydrodynamic resistance: minus the hydrodynamic force (7) along the velocity");
    LIFT_TOTAL = Variable::real_output("lift_total").unit("N").describe("upward (-Z earth) part of the hydrodynamic force (7), buoyancy excluded (eq. 40)");
    BUOYANCY_TOTAL = Variable::real_output("buoyancy_total").unit("N").describe("total buoyancy rho_w g sum Gamma_i (eq. 6)");
    THRUST_APPLIED = Variable::real_output("thrust_applied").unit("N").describe("the thrust acting (input or schedule)");
    WETTED_SURFACE = Variable::real_output("wetted_surface").unit("m2").describe("total wetted surface sum S_w,i (eq. 30)");
    IMMERSED_HULL = Variable::real_output("immersed_hull").unit("1").describe("immersed fraction gamma of the hull (eq. 29)");
    IMMERSED_LEG1 = Variable::real_output("immersed_leg1").unit("1").describe("immersed fraction of leg 1 (bow starboard)");
    IMMERSED_LEG2 = Variable::real_output("immersed_leg2").unit("1").describe("immersed fraction of leg 2 (bow port)");
    IMMERSED_LEG3 = Variable::real_output("immersed_leg3").unit("1").describe("immersed fraction of leg 3 (stern starboard)");
    IMMERSED_LEG4 = Variable::real_output("immersed_leg4").unit("1").describe("immersed fraction of leg 4 (stern port)");
    IMMERSED_FOIL1 = Variable::real_output("immersed_foil1").unit("1").describe("immersed fraction of foil 1");
    IMMERSED_FOIL2 = Variable::real_output("immersed_foil2").unit("1").describe("immersed fraction of foil 2");
    IMMERSED_FOIL3 = Variable::real_output("immersed_foil3").unit("1").describe("immersed fraction of foil 3");
    IMMERSED_FOIL4 = Variable::real_output("immersed_foil4").unit("1").describe("immersed fraction of foil 4");
    IMMERSED_RUD1 = Variable::real_output("immersed_rud1").unit("1").describe("immersed fraction of rudder 1");
    IMMERSED_RUD2 = Variable::real_output("immersed_rud2").unit("1").describe("immersed fraction of rudder 2");
    V_MIN = Variable::real_output("v_min").unit("m/s").display("kn").describe("minimum foiling speed of eq. (41): sqrt(m g / sum_foils 1/2 rho_w c_z L B c_L(delta_max) cos(dihedral))");
    WAVE_ELEVATION = Variable::real_output("wave_elevation").unit("m").describe("wave elevation at the CG's horizontal position, positive up");
    INTERNAL_STEPS = Variable::real_output("internal_steps").unit("1").describe("accepted integrator steps since initialisation");
    // ---- added after the first release: appended so that no value reference moves -----------
    WETTED_CHORD = Variable::integer_parameter("wetted_chord", 0).range(0.0, 1.0).describe("how eq. (32) measures the wetted chord of a component whose span is partly under water: 0 along its mid-span chord, as printed (S_z = L_w B_w: a dihedral foil with a dry mid-span has no wetted bottom, whatever its wetted span); 1 where the span is wetted (the bottom cut into 8 spanwise strips, each with its own wetted chord: S_z the wetted bottom area, L_w and the chord's wetted heights the strips' means weighted by their wetted chord)").source("paper 002 eqs. (31)-(33) print S_z = L_w B_w with L_w from EA, EA1 (mid-span) and B_w from EO2, EO4 (the span's ends); reading guide B.4 integrates the displaced volume in strips. The two agree when every chord of the span is alike");
}
