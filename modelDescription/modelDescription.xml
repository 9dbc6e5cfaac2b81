<?xml version="1.0" encoding="UTF-8"?>
<!-- The one list of the FMU's variables. build.rs reads it, checks it and generates the Rust
     value-reference table; the guid attribute is filled in with the guid derived from this file
     (guid attribute aside) and the crate version. Value references are unique across types. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="GantryCrane"
  guid="@GUID@"
  description="Nonlinear vibration of a moving gantry crane: 3D finite-element portal frame, travelling trolley, hoisted swinging payload"
  generationTool="gantry-crane build.rs"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="GantryCrane"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m4">
      <BaseUnit m="4"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: a physical guard rail was hit (slack cable, coupling not converged)"/>
    <Category name="logStatusError" description="Errors: refused calls and failed steps, with the reason (always logged)"/>
    <Category name="logEvents" description="Model events: a drive reached an end stop, the hoist stopped"/>
    <Category name="logCalls" description="Every FMI call with its arguments (only when named, or with logAll)"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="frame.L" valueReference="1" causality="parameter" variability="fixed" description="Top beam length L">
      <Real unit="m" start="12"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="frame.H" valueReference="2" causality="parameter" variability="fixed" description="Column height H">
      <Real unit="m" start="6"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="frame.nTop" valueReference="3" causality="parameter" variability="fixed" description="Elements on the top beam">
      <Integer min="1" max="10000" start="30"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="frame.nLeg" valueReference="4" causality="parameter" variability="fixed" description="Elements on each column">
      <Integer min="1" max="10000" start="20"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="material.E" valueReference="5" causality="parameter" variability="fixed" description="Young&apos;s modulus E">
      <Real unit="Pa" start="2.06e11"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="material.rho" valueReference="6" causality="parameter" variability="fixed" description="Density">
      <Real unit="kg/m3" start="7820"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="material.nu" valueReference="7" causality="parameter" variability="fixed" description="Poisson&apos;s ratio">
      <Real start="0.3"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="topBeam.A" valueReference="8" causality="parameter" variability="fixed" description="Top beam (IPE 300): Area">
      <Real unit="m2" start="53.8e-4"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="topBeam.Ivertical" valueReference="9" causality="parameter" variability="fixed" description="Top beam (IPE 300): Second moment for vertical bending">
      <Real unit="m4" start="8.356e-5"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="topBeam.Ilateral" valueReference="10" causality="parameter" variability="fixed" description="Top beam (IPE 300): Second moment for lateral bending">
      <Real unit="m4" start="6.038e-6"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="topBeam.J" valueReference="11" causality="parameter" variability="fixed" description="Top beam (IPE 300): St Venant torsion constant">
      <Real unit="m4" start="2.012e-7"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="topBeam.h" valueReference="12" causality="parameter" variability="fixed" description="Top beam (IPE 300): Section depth (vertical)">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="topBeam.b" valueReference="13" causality="parameter" variability="fixed" description="Top beam (IPE 300): Flange width (lateral)">
      <Real unit="m" start="0.15"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="legs.A" valueReference="14" causality="parameter" variability="fixed" description="Columns (UPN 200): Area">
      <Real unit="m2" start="32.2e-4"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="legs.IinPlane" valueReference="15" causality="parameter" variability="fixed" description="Columns (UPN 200): Second moment for sway in the frame plane (X)">
      <Real unit="m4" start="1.91e-5"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="legs.IoutOfPlane" valueReference="16" causality="parameter" variability="fixed" description="Columns (UPN 200): Second moment for sway out of the frame plane (Y)">
      <Real unit="m4" start="1.48e-6"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="legs.J" valueReference="17" causality="parameter" variability="fixed" description="Columns (UPN 200): St Venant torsion constant">
      <Real unit="m4" start="1.19e-7"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="legs.h" valueReference="18" causality="parameter" variability="fixed" description="Columns (UPN 200): Section depth (in plane)">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="legs.b" valueReference="19" causality="parameter" variability="fixed" description="Columns (UPN 200): Flange width (out of plane)">
      <Real unit="m" start="0.075"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="damping.ratio" valueReference="20" causality="parameter" variability="fixed" description="Rayleigh damping ratio on both fitted modes">
      <Real start="0.03"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="damping.mode1" valueReference="21" causality="parameter" variability="fixed" description="First fitted mode number (1-based)">
      <Integer min="1" max="100" start="1"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="damping.mode2" valueReference="22" causality="parameter" variability="fixed" description="Second fitted mode number (1-based)">
      <Integer min="1" max="100" start="2"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="damping.byFrequency" valueReference="23" causality="parameter" variability="fixed" description="Fit Rayleigh damping to damping.freq1/freq2 instead of two modes">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="damping.freq1" valueReference="24" causality="parameter" variability="fixed" description="First fitted frequency">
      <Real unit="Hz" start="1"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="damping.freq2" valueReference="25" causality="parameter" variability="fixed" description="Second fitted frequency">
      <Real unit="Hz" start="10"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="g" valueReference="26" causality="parameter" variability="fixed" description="Gravity">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="trolley.mass" valueReference="27" causality="parameter" variability="fixed" description="Trolley mass">
      <Real unit="kg" start="10"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="trolley.mode" valueReference="28" causality="parameter" variability="fixed" description="Trolley motion mode: 0 none, 1 trapezoid, 2 constant speed then stop, 3 input (acceleration), 4 force (trolley.forceIn drives the trolley)">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="trolley.s0" valueReference="29" causality="parameter" variability="fixed" description="Trolley profile: Start position along the beam">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="trolley.s1" valueReference="30" causality="parameter" variability="fixed" description="Trolley profile: End position along the beam">
      <Real unit="m" start="12"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="trolley.vmax" valueReference="31" causality="parameter" variability="fixed" description="Trolley profile: Cruise speed">
      <Real unit="m/s" start="2"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="trolley.accel" valueReference="32" causality="parameter" variability="fixed" description="Trolley profile: Acceleration">
      <Real unit="m/s2" start="1"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="trolley.decel" valueReference="33" causality="parameter" variability="fixed" description="Trolley profile: Deceleration">
      <Real unit="m/s2" start="1"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="trolley.tStart" valueReference="34" causality="parameter" variability="fixed" description="Trolley profile: Start time">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="trolley.brakeDecel" valueReference="64" causality="parameter" variability="fixed" description="Braking deceleration of the trolley in an emergency stop (trolley.mode 1, 2 or 3): it brakes to rest and holds">
      <Real unit="m/s2" start="1"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="trolley.driveMass" valueReference="62" causality="parameter" variability="fixed" description="Inertia of the trolley drive's wheels, gearbox and motor reflected to its travel (CraneDriveTrain's trolley.reflectedMass), carried with the trolley in trolley.mode = 4">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="gantry.mode" valueReference="35" causality="parameter" variability="fixed" description="Gantry motion mode: 0 none, 1 trapezoid, 2 constant speed then stop, 3 input (acceleration), 4 force (gantry.forceIn drives the gantry)">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="gantry.y0" valueReference="36" causality="parameter" variability="fixed" description="Gantry profile: Start position along the rails">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="gantry.y1" valueReference="37" causality="parameter" variability="fixed" description="Gantry profile: End position along the rails">
      <Real unit="m" start="9.6"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="gantry.vmax" valueReference="38" causality="parameter" variability="fixed" description="Gantry profile: Cruise speed">
      <Real unit="m/s" start="1.2"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="gantry.accel" valueReference="39" causality="parameter" variability="fixed" description="Gantry profile: Acceleration">
      <Real unit="m/s2" start="0.3"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="gantry.decel" valueReference="40" causality="parameter" variability="fixed" description="Gantry profile: Deceleration">
      <Real unit="m/s2" start="0.3"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="gantry.tStart" valueReference="41" causality="parameter" variability="fixed" description="Gantry profile: Start time">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="gantry.brakeDecel" valueReference="65" causality="parameter" variability="fixed" description="Braking deceleration of the gantry in an emergency stop (gantry.mode 1, 2 or 3): it brakes to rest and holds">
      <Real unit="m/s2" start="0.5"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="gantry.yMin" valueReference="73" causality="parameter" variability="fixed" description="The gantry's rail end towards -Y: its hard end stop (gantry modes 3 and 4)">
      <Real unit="m" start="-1000"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="gantry.yMax" valueReference="74" causality="parameter" variability="fixed" description="The gantry's rail end towards +Y: its hard end stop (gantry modes 3 and 4)">
      <Real unit="m" start="1000"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="gantry.driveMass" valueReference="63" causality="parameter" variability="fixed" description="Inertia of the gantry drives' wheels, gearboxes and motors reflected to its travel (CraneDriveTrain's gantry.reflectedMass), carried with the gantry in gantry.mode = 4">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="payload.mass" valueReference="42" causality="parameter" variability="fixed" description="Payload mass; 0 = no payload">
      <Real unit="kg" min="0" start="400"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="payload.model" valueReference="43" causality="parameter" variability="fixed" description="Payload equations: 0 nonlinear, 1 linear">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="payload.theta0X" valueReference="44" causality="parameter" variability="fixed" description="Initial swing angle towards +X">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="payload.theta0Y" valueReference="45" causality="parameter" variability="fixed" description="Initial swing angle towards +Y">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="payload.omega0X" valueReference="46" causality="parameter" variability="fixed" description="Initial swing rate about the X swing">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="payload.omega0Y" valueReference="47" causality="parameter" variability="fixed" description="Initial swing rate about the Y swing">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="hook.mass" valueReference="78" causality="parameter" variability="fixed" description="Mass of the hook block, always on the cable; the load (payload.mass) hangs from it while payload.attached is true. 0 allowed only while the load stays attached">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="ground.z" valueReference="81" causality="parameter" variability="fixed" description="Height of the landing surface in the ground frame (payload.z is measured in it): the load rests on it through a unilateral contact, the slings go slack when it carries the load, the hook stays on the cable; below the hook's start (the default, -1000 m, is out of reach)">
      <Real unit="m" start="-1000"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="ground.stiffness" valueReference="82" causality="parameter" variability="fixed" description="Contact stiffness of the ground under the load (a linear spring with a compression-only damper, like the buffers): the load sinks payload.mass g / stiffness into it at rest">
      <Real unit="N/m" min="0" start="1e6"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="ground.dampingRatio" valueReference="83" causality="parameter" variability="fixed" description="Damping ratio of the ground contact, c = 2 ratio sqrt(ground.stiffness payload.mass); the damper acts while the contact is compressed">
      <Real min="0" start="0.3"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="hoist.mode" valueReference="48" causality="parameter" variability="fixed" description="Hoist mode: 0 constant rate (length0 + rate0 t), 1 input (acceleration), 2 force (hoist.forceIn drives the cable)">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="hoist.length0" valueReference="49" causality="parameter" variability="fixed" description="Cable length at t = 0">
      <Real unit="m" start="5"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="hoist.rate0" valueReference="50" causality="parameter" variability="fixed" description="Cable length rate of the constant-rate mode">
      <Real unit="m/s" start="-0.05"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="hoist.minLength" valueReference="51" causality="parameter" variability="fixed" description="Cable length at which the hoist stops">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="hoist.maxLength" valueReference="67" causality="parameter" variability="fixed" description="Cable length at which the hoist stops paying out (lower limit switch of the hook), in every hoist mode">
      <Real unit="m" start="100"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="hoist.brakeDecel" valueReference="66" causality="parameter" variability="fixed" description="Braking deceleration of the cable length in an emergency stop (hoist.mode 0 or 1): the hoist brakes to rest and holds">
      <Real unit="m/s2" start="1"/>
    </ScalarVariable>
    <!-- 64 --><ScalarVariable name="buffer.trolleyStroke" valueReference="68" causality="parameter" variability="fixed" description="Stroke of the trolley's end buffers: the last buffer.trolleyStroke of the top beam at each end, up to the hard end stop at 0 and frame.L (with buffer.trolleyStiffness &gt; 0)">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <!-- 65 --><ScalarVariable name="buffer.trolleyStiffness" valueReference="69" causality="parameter" variability="fixed" description="Spring stiffness of the trolley's end buffers (a linear spring with a compression-only damper); 0 = no buffers, the hard end stops only">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <!-- 66 --><ScalarVariable name="buffer.gantryStroke" valueReference="70" causality="parameter" variability="fixed" description="Stroke of the gantry's end buffers: the last buffer.gantryStroke of the rails at each end, up to the hard end stops at gantry.yMin and gantry.yMax (with buffer.gantryStiffness &gt; 0)">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <!-- 67 --><ScalarVariable name="buffer.gantryStiffness" valueReference="71" causality="parameter" variability="fixed" description="Spring stiffness of the gantry's end buffers (a linear spring with a compression-only damper); 0 = no buffers, the hard end stops only">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <!-- 68 --><ScalarVariable name="buffer.hoistStroke" valueReference="84" causality="parameter" variability="fixed" description="Travel of the rope-limit buffers of a force-driven hoist (hoist.mode = 2): the last stroke of rope before hoist.maxLength and after hoist.minLength, where a spring with a compression-only damper (buffer.dampingRatio, on the hanging mass and the drum's) cushions the hard end">
      <Real unit="m" min="0" start="0.2"/>
    </ScalarVariable>
    <!-- 69 --><ScalarVariable name="buffer.hoistStiffness" valueReference="85" causality="parameter" variability="fixed" description="Spring stiffness of the rope-limit buffers of a force-driven hoist; 0 = no buffers, the hard ends at hoist.minLength and hoist.maxLength only">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 70 --><ScalarVariable name="buffer.dampingRatio" valueReference="72" causality="parameter" variability="fixed" description="Damping ratio of the buffers' dampers, c = 2 ratio sqrt(k m) with m the mass the axis moves rigidly (trolley: trolley.mass + trolley.driveMass; gantry: the whole crane with gantry.driveMass); the damper acts while the buffer is compressed, its spring returns undamped">
      <Real min="0" start="0.3"/>
    </ScalarVariable>
    <!-- 71 --><ScalarVariable name="wind.payloadArea" valueReference="75" causality="parameter" variability="fixed" description="The load's area exposed to the wind; its drag 0.5 wind.airDensity wind.payloadCd A |u| u with u the wind relative to the moving load (so it also damps the swing in still air); 0 = no drag">
      <Real unit="m2" min="0" start="0"/>
    </ScalarVariable>
    <!-- 72 --><ScalarVariable name="wind.payloadCd" valueReference="76" causality="parameter" variability="fixed" description="Drag coefficient of the load">
      <Real min="0" start="1.2"/>
    </ScalarVariable>
    <!-- 73 --><ScalarVariable name="wind.memberWidth" valueReference="79" causality="parameter" variability="fixed" description="Width of the frame's members facing the wind; their drag per unit length 0.5 wind.airDensity wind.memberCd b |u| u with u the wind relative to the member, normal to it (lumped at the nodes); 0 = no drag on the frame">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 74 --><ScalarVariable name="wind.memberCd" valueReference="80" causality="parameter" variability="fixed" description="Drag coefficient of the frame's members (2.0 for an I or channel section broadside on)">
      <Real min="0" start="2"/>
    </ScalarVariable>
    <!-- 75 --><ScalarVariable name="wind.airDensity" valueReference="77" causality="parameter" variability="fixed" description="Density of the air">
      <Real unit="kg/m3" min="0" start="1.225"/>
    </ScalarVariable>
    <!-- 76 --><ScalarVariable name="hoist.driveMass" valueReference="61" causality="parameter" variability="fixed" description="Inertia of the hoist's drum, gearbox and motor reflected to the rope (CraneDriveTrain's hoist.reflectedMass), carried with the payload in hoist.mode = 2">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- 77 --><ScalarVariable name="options.planar" valueReference="52" causality="parameter" variability="fixed" description="The 2D frame: out-of-plane DOFs restrained">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 78 --><ScalarVariable name="options.convectiveTerms" valueReference="53" causality="parameter" variability="fixed" description="Include the convective terms of the moving contact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 79 --><ScalarVariable name="options.smoothContact" valueReference="87" causality="parameter" variability="fixed" description="Carry the moving contact&apos;s axial share along the top beam by a C2 interpolation (a quintic on the nodal strains), so that node crossings leave no ringing; false gives the element&apos;s linear axial functions. Bending always uses the element&apos;s Hermite cubics">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 80 --><ScalarVariable name="options.gantryInertia" valueReference="54" causality="parameter" variability="fixed" description="Include the gantry&apos;s inertial load">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 81 --><ScalarVariable name="options.selfWeight" valueReference="55" causality="parameter" variability="fixed" description="Include the frame&apos;s self weight">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 82 --><ScalarVariable name="options.initialEquilibrium" valueReference="56" causality="parameter" variability="fixed" description="Start from static equilibrium">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 83 --><ScalarVariable name="solver.dt" valueReference="57" causality="parameter" variability="fixed" description="Internal time step">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <!-- 84 --><ScalarVariable name="solver.maxIterations" valueReference="58" causality="parameter" variability="fixed" description="Coupling iterations per internal step">
      <Integer min="1" max="1000" start="20"/>
    </ScalarVariable>
    <!-- 85 --><ScalarVariable name="solver.tolerance" valueReference="59" causality="parameter" variability="fixed" description="Relative convergence tolerance of the coupling iteration">
      <Real start="1e-10"/>
    </ScalarVariable>
    <!-- 86 --><ScalarVariable name="solver.rhoInf" valueReference="60" causality="parameter" variability="fixed" description="Spectral radius at infinite frequency of the generalized-alpha integrator (1 = Newmark average acceleration, no numerical damping; lower damps the unresolved high modes after forcing jumps)">
      <Real min="0" max="1" start="0.9"/>
    </ScalarVariable>
    <!-- 87 --><ScalarVariable name="solver.periodCorrection" valueReference="86" causality="parameter" variability="fixed" description="Correct the period error of the frame modes the internal step resolves (of the six lowest, those with omega h up to 1 in each internal step) by a modal mass correction of the step; false gives the plain generalized-alpha step">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 88 --><ScalarVariable name="frame.nDof" valueReference="101" causality="calculatedParameter" variability="fixed" initial="calculated" description="Free structural degrees of freedom">
      <Integer/>
    </ScalarVariable>
    <!-- 89 --><ScalarVariable name="frame.f1" valueReference="102" causality="calculatedParameter" variability="fixed" initial="calculated" description="Lowest natural frequency of the bare frame">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 90 --><ScalarVariable name="frame.f2" valueReference="103" causality="calculatedParameter" variability="fixed" initial="calculated" description="Second natural frequency of the bare frame">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 91 --><ScalarVariable name="damping.alphaM" valueReference="104" causality="calculatedParameter" variability="fixed" initial="calculated" description="Rayleigh mass coefficient">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- 92 --><ScalarVariable name="damping.betaK" valueReference="105" causality="calculatedParameter" variability="fixed" initial="calculated" description="Rayleigh stiffness coefficient">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 93 --><ScalarVariable name="static.midspanZ" valueReference="106" causality="calculatedParameter" variability="fixed" initial="calculated" description="Static mid-span deflection with trolley and payload at mid-span">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 94 --><ScalarVariable name="trolley.accelerationIn" valueReference="201" causality="input" variability="continuous" description="Trolley acceleration (trolley.mode = 3)">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 95 --><ScalarVariable name="gantry.accelerationIn" valueReference="202" causality="input" variability="continuous" description="Gantry acceleration (gantry.mode = 3)">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 96 --><ScalarVariable name="hoist.accelerationIn" valueReference="203" causality="input" variability="continuous" description="Cable length acceleration (hoist.mode = 1)">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 97 --><ScalarVariable name="hoist.forceIn" valueReference="204" causality="input" variability="continuous" description="Rope pull of the hoist drive on the cable (hoist.mode = 2): positive holds the payload up, payload.mass g holds it at rest; the start value holds the default 400 kg">
      <Real unit="N" start="3924"/>
    </ScalarVariable>
    <!-- 98 --><ScalarVariable name="trolley.forceIn" valueReference="205" causality="input" variability="continuous" description="Drive force on the trolley along +X of the beam (trolley.mode = 4): the trolley moves under it, the cable's pull and the frame's motion">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 99 --><ScalarVariable name="gantry.forceIn" valueReference="206" causality="input" variability="continuous" description="Drive force on the gantry along +Y of the rails (gantry.mode = 4): the whole portal with trolley and payload moves under it">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 100 --><ScalarVariable name="emergencyStop" valueReference="207" causality="input" variability="discrete" description="Emergency stop: while true, every axis in profile or acceleration mode brakes at its brakeDecel to rest and holds; a profile-driven axis stays held after it turns false, an acceleration-driven one follows its input again; force-driven axes are braked by their drive train">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 101 --><ScalarVariable name="wind.speed" valueReference="208" causality="input" variability="continuous" description="In-service wind speed, uniform and horizontal (its drag acts on the load: wind.payloadArea)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 102 --><ScalarVariable name="wind.direction" valueReference="209" causality="input" variability="continuous" description="Direction the wind blows towards, from +X towards +Y">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 103 --><ScalarVariable name="payload.attached" valueReference="210" causality="input" variability="discrete" description="The load hangs on the hook; false releases it at once (the hoist-load release of EN 13001-2: the hook alone stays on the cable, the load takes its energy away, energy.released); true picks a load at rest up at the hook (a plastic catch)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 104 --><ScalarVariable name="midspan.x" valueReference="301" causality="output" variability="continuous" description="Displacement of the mid-span point C_P along X">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 105 --><ScalarVariable name="midspan.y" valueReference="302" causality="output" variability="continuous" description="Displacement of C_P along Y">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 106 --><ScalarVariable name="midspan.z" valueReference="303" causality="output" variability="continuous" description="Displacement of C_P along Z (up)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 107 --><ScalarVariable name="midspan.moment" valueReference="304" causality="output" variability="continuous" description="Vertical-plane bending moment at C_P, sagging positive">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 108 --><ScalarVariable name="midspan.lateralMoment" valueReference="305" causality="output" variability="continuous" description="Lateral-plane bending moment at C_P">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 109 --><ScalarVariable name="midspan.axialForce" valueReference="306" causality="output" variability="continuous" description="Axial force at C_P, tension positive">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 110 --><ScalarVariable name="midspan.stress" valueReference="307" causality="output" variability="continuous" description="Combined normal stress at C_P">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- 111 --><ScalarVariable name="trolley.s" valueReference="308" causality="output" variability="continuous" description="Trolley position along the beam">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 112 --><ScalarVariable name="trolley.v" valueReference="309" causality="output" variability="continuous" description="Trolley speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 113 --><ScalarVariable name="trolley.a" valueReference="310" causality="output" variability="continuous" description="Trolley acceleration">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 114 --><ScalarVariable name="gantry.y" valueReference="311" causality="output" variability="continuous" description="Gantry position along the rails">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 115 --><ScalarVariable name="gantry.v" valueReference="312" causality="output" variability="continuous" description="Gantry speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 116 --><ScalarVariable name="gantry.a" valueReference="313" causality="output" variability="continuous" description="Gantry acceleration">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 117 --><ScalarVariable name="hoist.length" valueReference="314" causality="output" variability="continuous" description="Cable length">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 118 --><ScalarVariable name="hoist.rate" valueReference="315" causality="output" variability="continuous" description="Cable length rate">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 119 --><ScalarVariable name="hoist.acceleration" valueReference="316" causality="output" variability="continuous" description="Cable length acceleration">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 120 --><ScalarVariable name="hoist.liftSpeed" valueReference="351" causality="output" variability="continuous" description="Hoisting speed of the payload's cable, positive hoisting up: -hoist.rate (the velocity of the hoist's mechanical port, whose force is hoist.forceIn; hoist.power is their product)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 121 --><ScalarVariable name="payload.thetaX" valueReference="317" causality="output" variability="continuous" description="Swing angle from the vertical towards +X">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 122 --><ScalarVariable name="payload.thetaY" valueReference="318" causality="output" variability="continuous" description="Swing angle from the vertical towards +Y">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 123 --><ScalarVariable name="payload.x" valueReference="319" causality="output" variability="continuous" description="Payload position X (ground frame)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 124 --><ScalarVariable name="payload.y" valueReference="320" causality="output" variability="continuous" description="Payload position Y (ground frame)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 125 --><ScalarVariable name="payload.z" valueReference="321" causality="output" variability="continuous" description="Payload position Z (ground frame)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 126 --><ScalarVariable name="cable.tension" valueReference="322" causality="output" variability="continuous" description="Cable tension">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 127 --><ScalarVariable name="payload.groundForce" valueReference="357" causality="output" variability="continuous" description="Force of the ground on the load, upward (0 off the ground); its spring's energy is in energy.strain, its damper's work in energy.dissipated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 128 --><ScalarVariable name="contact.fx" valueReference="323" causality="output" variability="continuous" description="Force of trolley and cable on the beam, X">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 129 --><ScalarVariable name="contact.fy" valueReference="324" causality="output" variability="continuous" description="Force of trolley and cable on the beam, Y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 130 --><ScalarVariable name="contact.fz" valueReference="325" causality="output" variability="continuous" description="Force of trolley and cable on the beam, Z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 131 --><ScalarVariable name="drive.trolleyForce" valueReference="326" causality="output" variability="continuous" description="Force the trolley drive must deliver">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 132 --><ScalarVariable name="drive.gantryForce" valueReference="327" causality="output" variability="continuous" description="Force the gantry drive must deliver">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 133 --><ScalarVariable name="drive.hoistForce" valueReference="328" causality="output" variability="continuous" description="Force the hoist must deliver">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 134 --><ScalarVariable name="trolley.bufferForce" valueReference="353" causality="output" variability="continuous" description="Force of the end buffers on the trolley along +X (0 off contact); its spring's energy is in energy.strain, its damper's work in energy.dissipated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 135 --><ScalarVariable name="gantry.bufferForce" valueReference="354" causality="output" variability="continuous" description="Force of the end buffers on the gantry along +Y (0 off contact); its spring's energy is in energy.strain, its damper's work in energy.dissipated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 136 --><ScalarVariable name="hoist.bufferForce" valueReference="358" causality="output" variability="continuous" description="Force of the rope-limit buffers along the rope, + paying out (0 off contact or without them); its spring's energy is in energy.strain, its damper's work in energy.dissipated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 137 --><ScalarVariable name="wind.work" valueReference="355" causality="output" variability="continuous" description="Work of the wind on the load since t = 0: drive work + wind.work = the change of kinetic + strain + potential energy + energy.dissipated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 138 --><ScalarVariable name="energy.released" valueReference="356" causality="output" variability="continuous" description="Energy the released loads took with them (kinetic, and potential above z = 0), less that the picked-up loads brought: drive work + wind.work = the change of kinetic + strain + potential energy + energy.dissipated + energy.released">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 139 --><ScalarVariable name="base.Rx" valueReference="329" causality="output" variability="continuous" description="Sum of both base reactions, X">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 140 --><ScalarVariable name="base.Ry" valueReference="330" causality="output" variability="continuous" description="Sum of both base reactions, Y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 141 --><ScalarVariable name="base.Rz" valueReference="331" causality="output" variability="continuous" description="Sum of both base reactions, Z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 142 --><ScalarVariable name="max.midspanZ" valueReference="332" causality="output" variability="continuous" description="Running maximum of |midspan.z| since t = 0">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 143 --><ScalarVariable name="max.swing" valueReference="333" causality="output" variability="continuous" description="Running maximum swing angle since t = 0">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 144 --><ScalarVariable name="max.tension" valueReference="334" causality="output" variability="continuous" description="Running maximum of the cable tension since t = 0">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 145 --><ScalarVariable name="max.stress" valueReference="335" causality="output" variability="continuous" description="Running maximum of |midspan.stress| since t = 0">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- 146 --><ScalarVariable name="trolley.power" valueReference="341" causality="output" variability="continuous" description="Mechanical power the trolley drive delivers: the force along the deformed beam times the trolley's speed along it">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 147 --><ScalarVariable name="gantry.power" valueReference="342" causality="output" variability="continuous" description="Mechanical power the gantry drive delivers: drive.gantryForce times gantry.v">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 148 --><ScalarVariable name="hoist.power" valueReference="343" causality="output" variability="continuous" description="Mechanical power the hoist delivers to the cable: cable.tension times the hoisting speed (-hoist.rate), positive while hoisting up">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 149 --><ScalarVariable name="trolley.work" valueReference="344" causality="output" variability="continuous" description="Work of the trolley drive since t = 0 (trolley.power integrated over every internal step)">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 150 --><ScalarVariable name="gantry.work" valueReference="345" causality="output" variability="continuous" description="Work of the gantry drive since t = 0">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 151 --><ScalarVariable name="hoist.work" valueReference="346" causality="output" variability="continuous" description="Work of the hoist since t = 0">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 152 --><ScalarVariable name="energy.kinetic" valueReference="347" causality="output" variability="continuous" description="Kinetic energy of frame, trolley and payload in the ground frame">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 153 --><ScalarVariable name="energy.strain" valueReference="348" causality="output" variability="continuous" description="Strain energy of the frame, 1/2 q^T K q">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 154 --><ScalarVariable name="energy.potential" valueReference="349" causality="output" variability="continuous" description="Gravity potential of trolley and payload (and of the frame with options.selfWeight) relative to t = 0">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 155 --><ScalarVariable name="energy.dissipated" valueReference="350" causality="output" variability="continuous" description="Work of the Rayleigh damping since t = 0; drive work = change of kinetic + strain + potential + dissipated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 156 --><ScalarVariable name="flag.slackCable" valueReference="336" causality="output" variability="discrete" description="Alarm: the cable went slack">
      <Boolean/>
    </ScalarVariable>
    <!-- 157 --><ScalarVariable name="flag.endStop" valueReference="337" causality="output" variability="discrete" description="Alarm: a drive reached an end stop">
      <Boolean/>
    </ScalarVariable>
    <!-- 158 --><ScalarVariable name="flag.notConverged" valueReference="338" causality="output" variability="discrete" description="Alarm: the coupling iteration did not converge">
      <Boolean/>
    </ScalarVariable>
    <!-- 159 --><ScalarVariable name="flag.minLength" valueReference="339" causality="output" variability="discrete" description="Alarm: the cable reached hoist.minLength">
      <Boolean/>
    </ScalarVariable>
    <!-- 160 --><ScalarVariable name="flag.maxLength" valueReference="352" causality="output" variability="discrete" description="Alarm: the cable reached hoist.maxLength">
      <Boolean/>
    </ScalarVariable>
    <!-- 161 --><ScalarVariable name="flag.coarseStep" valueReference="340" causality="output" variability="discrete" description="Alarm: solver.dt exceeds a tenth of the payload's swing period">
      <Boolean/>
    </ScalarVariable>
    <!-- 162 --><ScalarVariable name="frame.x0[1]" valueReference="1301" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 163 --><ScalarVariable name="frame.x0[2]" valueReference="1302" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 164 --><ScalarVariable name="frame.x0[3]" valueReference="1303" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 165 --><ScalarVariable name="frame.x0[4]" valueReference="1304" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 166 --><ScalarVariable name="frame.x0[5]" valueReference="1305" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 167 --><ScalarVariable name="frame.x0[6]" valueReference="1306" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 168 --><ScalarVariable name="frame.x0[7]" valueReference="1307" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 169 --><ScalarVariable name="frame.x0[8]" valueReference="1308" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 170 --><ScalarVariable name="frame.x0[9]" valueReference="1309" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 171 --><ScalarVariable name="frame.x0[10]" valueReference="1310" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 172 --><ScalarVariable name="frame.x0[11]" valueReference="1311" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 173 --><ScalarVariable name="frame.x0[12]" valueReference="1312" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 174 --><ScalarVariable name="frame.x0[13]" valueReference="1313" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 175 --><ScalarVariable name="frame.x0[14]" valueReference="1314" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 176 --><ScalarVariable name="frame.x0[15]" valueReference="1315" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 177 --><ScalarVariable name="frame.x0[16]" valueReference="1316" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 178 --><ScalarVariable name="frame.x0[17]" valueReference="1317" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 179 --><ScalarVariable name="frame.x0[18]" valueReference="1318" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 180 --><ScalarVariable name="frame.x0[19]" valueReference="1319" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 181 --><ScalarVariable name="frame.x0[20]" valueReference="1320" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 182 --><ScalarVariable name="frame.x0[21]" valueReference="1321" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 183 --><ScalarVariable name="frame.x0[22]" valueReference="1322" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 184 --><ScalarVariable name="frame.x0[23]" valueReference="1323" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 185 --><ScalarVariable name="frame.x0[24]" valueReference="1324" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 186 --><ScalarVariable name="frame.x0[25]" valueReference="1325" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 187 --><ScalarVariable name="frame.x0[26]" valueReference="1326" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 188 --><ScalarVariable name="frame.x0[27]" valueReference="1327" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 189 --><ScalarVariable name="frame.x0[28]" valueReference="1328" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 190 --><ScalarVariable name="frame.x0[29]" valueReference="1329" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 191 --><ScalarVariable name="frame.x0[30]" valueReference="1330" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 192 --><ScalarVariable name="frame.x0[31]" valueReference="1331" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 193 --><ScalarVariable name="frame.x0[32]" valueReference="1332" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 194 --><ScalarVariable name="frame.x0[33]" valueReference="1333" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 195 --><ScalarVariable name="frame.x0[34]" valueReference="1334" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 196 --><ScalarVariable name="frame.x0[35]" valueReference="1335" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 197 --><ScalarVariable name="frame.x0[36]" valueReference="1336" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 198 --><ScalarVariable name="frame.x0[37]" valueReference="1337" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 199 --><ScalarVariable name="frame.x0[38]" valueReference="1338" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 200 --><ScalarVariable name="frame.x0[39]" valueReference="1339" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 201 --><ScalarVariable name="frame.x0[40]" valueReference="1340" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 202 --><ScalarVariable name="frame.x0[41]" valueReference="1341" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 203 --><ScalarVariable name="frame.x0[42]" valueReference="1342" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 204 --><ScalarVariable name="frame.x0[43]" valueReference="1343" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 205 --><ScalarVariable name="frame.x0[44]" valueReference="1344" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 206 --><ScalarVariable name="frame.x0[45]" valueReference="1345" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 207 --><ScalarVariable name="frame.x0[46]" valueReference="1346" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 208 --><ScalarVariable name="frame.x0[47]" valueReference="1347" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 209 --><ScalarVariable name="frame.x0[48]" valueReference="1348" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 210 --><ScalarVariable name="frame.x0[49]" valueReference="1349" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 211 --><ScalarVariable name="frame.x0[50]" valueReference="1350" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 212 --><ScalarVariable name="frame.x0[51]" valueReference="1351" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 213 --><ScalarVariable name="frame.x0[52]" valueReference="1352" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 214 --><ScalarVariable name="frame.x0[53]" valueReference="1353" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 215 --><ScalarVariable name="frame.x0[54]" valueReference="1354" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 216 --><ScalarVariable name="frame.x0[55]" valueReference="1355" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 217 --><ScalarVariable name="frame.x0[56]" valueReference="1356" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 218 --><ScalarVariable name="frame.x0[57]" valueReference="1357" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 219 --><ScalarVariable name="frame.x0[58]" valueReference="1358" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 220 --><ScalarVariable name="frame.x0[59]" valueReference="1359" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 221 --><ScalarVariable name="frame.x0[60]" valueReference="1360" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 222 --><ScalarVariable name="frame.x0[61]" valueReference="1361" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 223 --><ScalarVariable name="frame.x0[62]" valueReference="1362" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 224 --><ScalarVariable name="frame.x0[63]" valueReference="1363" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 225 --><ScalarVariable name="frame.x0[64]" valueReference="1364" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 226 --><ScalarVariable name="frame.x0[65]" valueReference="1365" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 227 --><ScalarVariable name="frame.x0[66]" valueReference="1366" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 228 --><ScalarVariable name="frame.x0[67]" valueReference="1367" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 229 --><ScalarVariable name="frame.x0[68]" valueReference="1368" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 230 --><ScalarVariable name="frame.x0[69]" valueReference="1369" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 231 --><ScalarVariable name="frame.x0[70]" valueReference="1370" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 232 --><ScalarVariable name="frame.x0[71]" valueReference="1371" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed X of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 233 --><ScalarVariable name="frame.z0[1]" valueReference="1401" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 234 --><ScalarVariable name="frame.z0[2]" valueReference="1402" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 235 --><ScalarVariable name="frame.z0[3]" valueReference="1403" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 236 --><ScalarVariable name="frame.z0[4]" valueReference="1404" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 237 --><ScalarVariable name="frame.z0[5]" valueReference="1405" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 238 --><ScalarVariable name="frame.z0[6]" valueReference="1406" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 239 --><ScalarVariable name="frame.z0[7]" valueReference="1407" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 240 --><ScalarVariable name="frame.z0[8]" valueReference="1408" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 241 --><ScalarVariable name="frame.z0[9]" valueReference="1409" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 242 --><ScalarVariable name="frame.z0[10]" valueReference="1410" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 243 --><ScalarVariable name="frame.z0[11]" valueReference="1411" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 244 --><ScalarVariable name="frame.z0[12]" valueReference="1412" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 245 --><ScalarVariable name="frame.z0[13]" valueReference="1413" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 246 --><ScalarVariable name="frame.z0[14]" valueReference="1414" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 247 --><ScalarVariable name="frame.z0[15]" valueReference="1415" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 248 --><ScalarVariable name="frame.z0[16]" valueReference="1416" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 249 --><ScalarVariable name="frame.z0[17]" valueReference="1417" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 250 --><ScalarVariable name="frame.z0[18]" valueReference="1418" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 251 --><ScalarVariable name="frame.z0[19]" valueReference="1419" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 252 --><ScalarVariable name="frame.z0[20]" valueReference="1420" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 253 --><ScalarVariable name="frame.z0[21]" valueReference="1421" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 254 --><ScalarVariable name="frame.z0[22]" valueReference="1422" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 255 --><ScalarVariable name="frame.z0[23]" valueReference="1423" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 256 --><ScalarVariable name="frame.z0[24]" valueReference="1424" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 257 --><ScalarVariable name="frame.z0[25]" valueReference="1425" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 258 --><ScalarVariable name="frame.z0[26]" valueReference="1426" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 259 --><ScalarVariable name="frame.z0[27]" valueReference="1427" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 260 --><ScalarVariable name="frame.z0[28]" valueReference="1428" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 261 --><ScalarVariable name="frame.z0[29]" valueReference="1429" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 262 --><ScalarVariable name="frame.z0[30]" valueReference="1430" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 263 --><ScalarVariable name="frame.z0[31]" valueReference="1431" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 264 --><ScalarVariable name="frame.z0[32]" valueReference="1432" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 265 --><ScalarVariable name="frame.z0[33]" valueReference="1433" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 266 --><ScalarVariable name="frame.z0[34]" valueReference="1434" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 267 --><ScalarVariable name="frame.z0[35]" valueReference="1435" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 268 --><ScalarVariable name="frame.z0[36]" valueReference="1436" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 269 --><ScalarVariable name="frame.z0[37]" valueReference="1437" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 270 --><ScalarVariable name="frame.z0[38]" valueReference="1438" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 271 --><ScalarVariable name="frame.z0[39]" valueReference="1439" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 272 --><ScalarVariable name="frame.z0[40]" valueReference="1440" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 273 --><ScalarVariable name="frame.z0[41]" valueReference="1441" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 274 --><ScalarVariable name="frame.z0[42]" valueReference="1442" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 275 --><ScalarVariable name="frame.z0[43]" valueReference="1443" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 276 --><ScalarVariable name="frame.z0[44]" valueReference="1444" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 277 --><ScalarVariable name="frame.z0[45]" valueReference="1445" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 278 --><ScalarVariable name="frame.z0[46]" valueReference="1446" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 279 --><ScalarVariable name="frame.z0[47]" valueReference="1447" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 280 --><ScalarVariable name="frame.z0[48]" valueReference="1448" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 281 --><ScalarVariable name="frame.z0[49]" valueReference="1449" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 282 --><ScalarVariable name="frame.z0[50]" valueReference="1450" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 283 --><ScalarVariable name="frame.z0[51]" valueReference="1451" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 284 --><ScalarVariable name="frame.z0[52]" valueReference="1452" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 285 --><ScalarVariable name="frame.z0[53]" valueReference="1453" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 286 --><ScalarVariable name="frame.z0[54]" valueReference="1454" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 287 --><ScalarVariable name="frame.z0[55]" valueReference="1455" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 288 --><ScalarVariable name="frame.z0[56]" valueReference="1456" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 289 --><ScalarVariable name="frame.z0[57]" valueReference="1457" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 290 --><ScalarVariable name="frame.z0[58]" valueReference="1458" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 291 --><ScalarVariable name="frame.z0[59]" valueReference="1459" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 292 --><ScalarVariable name="frame.z0[60]" valueReference="1460" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 293 --><ScalarVariable name="frame.z0[61]" valueReference="1461" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 294 --><ScalarVariable name="frame.z0[62]" valueReference="1462" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 295 --><ScalarVariable name="frame.z0[63]" valueReference="1463" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 296 --><ScalarVariable name="frame.z0[64]" valueReference="1464" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 297 --><ScalarVariable name="frame.z0[65]" valueReference="1465" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 298 --><ScalarVariable name="frame.z0[66]" valueReference="1466" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 299 --><ScalarVariable name="frame.z0[67]" valueReference="1467" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 300 --><ScalarVariable name="frame.z0[68]" valueReference="1468" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 301 --><ScalarVariable name="frame.z0[69]" valueReference="1469" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 302 --><ScalarVariable name="frame.z0[70]" valueReference="1470" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 303 --><ScalarVariable name="frame.z0[71]" valueReference="1471" causality="calculatedParameter" variability="fixed" initial="calculated" description="Undeformed Z of frame station k in the gantry frame; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 304 --><ScalarVariable name="frame.ux[1]" valueReference="1001" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 305 --><ScalarVariable name="frame.ux[2]" valueReference="1002" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 306 --><ScalarVariable name="frame.ux[3]" valueReference="1003" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 307 --><ScalarVariable name="frame.ux[4]" valueReference="1004" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 308 --><ScalarVariable name="frame.ux[5]" valueReference="1005" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 309 --><ScalarVariable name="frame.ux[6]" valueReference="1006" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 310 --><ScalarVariable name="frame.ux[7]" valueReference="1007" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 311 --><ScalarVariable name="frame.ux[8]" valueReference="1008" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 312 --><ScalarVariable name="frame.ux[9]" valueReference="1009" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 313 --><ScalarVariable name="frame.ux[10]" valueReference="1010" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 314 --><ScalarVariable name="frame.ux[11]" valueReference="1011" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 315 --><ScalarVariable name="frame.ux[12]" valueReference="1012" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 316 --><ScalarVariable name="frame.ux[13]" valueReference="1013" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 317 --><ScalarVariable name="frame.ux[14]" valueReference="1014" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 318 --><ScalarVariable name="frame.ux[15]" valueReference="1015" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 319 --><ScalarVariable name="frame.ux[16]" valueReference="1016" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 320 --><ScalarVariable name="frame.ux[17]" valueReference="1017" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 321 --><ScalarVariable name="frame.ux[18]" valueReference="1018" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 322 --><ScalarVariable name="frame.ux[19]" valueReference="1019" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 323 --><ScalarVariable name="frame.ux[20]" valueReference="1020" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 324 --><ScalarVariable name="frame.ux[21]" valueReference="1021" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 325 --><ScalarVariable name="frame.ux[22]" valueReference="1022" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 326 --><ScalarVariable name="frame.ux[23]" valueReference="1023" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 327 --><ScalarVariable name="frame.ux[24]" valueReference="1024" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 328 --><ScalarVariable name="frame.ux[25]" valueReference="1025" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 329 --><ScalarVariable name="frame.ux[26]" valueReference="1026" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 330 --><ScalarVariable name="frame.ux[27]" valueReference="1027" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 331 --><ScalarVariable name="frame.ux[28]" valueReference="1028" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 332 --><ScalarVariable name="frame.ux[29]" valueReference="1029" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 333 --><ScalarVariable name="frame.ux[30]" valueReference="1030" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 334 --><ScalarVariable name="frame.ux[31]" valueReference="1031" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 335 --><ScalarVariable name="frame.ux[32]" valueReference="1032" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 336 --><ScalarVariable name="frame.ux[33]" valueReference="1033" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 337 --><ScalarVariable name="frame.ux[34]" valueReference="1034" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 338 --><ScalarVariable name="frame.ux[35]" valueReference="1035" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 339 --><ScalarVariable name="frame.ux[36]" valueReference="1036" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 340 --><ScalarVariable name="frame.ux[37]" valueReference="1037" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 341 --><ScalarVariable name="frame.ux[38]" valueReference="1038" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 342 --><ScalarVariable name="frame.ux[39]" valueReference="1039" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 343 --><ScalarVariable name="frame.ux[40]" valueReference="1040" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 344 --><ScalarVariable name="frame.ux[41]" valueReference="1041" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 345 --><ScalarVariable name="frame.ux[42]" valueReference="1042" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 346 --><ScalarVariable name="frame.ux[43]" valueReference="1043" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 347 --><ScalarVariable name="frame.ux[44]" valueReference="1044" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 348 --><ScalarVariable name="frame.ux[45]" valueReference="1045" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 349 --><ScalarVariable name="frame.ux[46]" valueReference="1046" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 350 --><ScalarVariable name="frame.ux[47]" valueReference="1047" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 351 --><ScalarVariable name="frame.ux[48]" valueReference="1048" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 352 --><ScalarVariable name="frame.ux[49]" valueReference="1049" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 353 --><ScalarVariable name="frame.ux[50]" valueReference="1050" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 354 --><ScalarVariable name="frame.ux[51]" valueReference="1051" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 355 --><ScalarVariable name="frame.ux[52]" valueReference="1052" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 356 --><ScalarVariable name="frame.ux[53]" valueReference="1053" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 357 --><ScalarVariable name="frame.ux[54]" valueReference="1054" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 358 --><ScalarVariable name="frame.ux[55]" valueReference="1055" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 359 --><ScalarVariable name="frame.ux[56]" valueReference="1056" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 360 --><ScalarVariable name="frame.ux[57]" valueReference="1057" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 361 --><ScalarVariable name="frame.ux[58]" valueReference="1058" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 362 --><ScalarVariable name="frame.ux[59]" valueReference="1059" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 363 --><ScalarVariable name="frame.ux[60]" valueReference="1060" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 364 --><ScalarVariable name="frame.ux[61]" valueReference="1061" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 365 --><ScalarVariable name="frame.ux[62]" valueReference="1062" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 366 --><ScalarVariable name="frame.ux[63]" valueReference="1063" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 367 --><ScalarVariable name="frame.ux[64]" valueReference="1064" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 368 --><ScalarVariable name="frame.ux[65]" valueReference="1065" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 369 --><ScalarVariable name="frame.ux[66]" valueReference="1066" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 370 --><ScalarVariable name="frame.ux[67]" valueReference="1067" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 371 --><ScalarVariable name="frame.ux[68]" valueReference="1068" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 372 --><ScalarVariable name="frame.ux[69]" valueReference="1069" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 373 --><ScalarVariable name="frame.ux[70]" valueReference="1070" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 374 --><ScalarVariable name="frame.ux[71]" valueReference="1071" causality="output" variability="continuous" description="Elastic displacement along X of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 375 --><ScalarVariable name="frame.uy[1]" valueReference="1101" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 376 --><ScalarVariable name="frame.uy[2]" valueReference="1102" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 377 --><ScalarVariable name="frame.uy[3]" valueReference="1103" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 378 --><ScalarVariable name="frame.uy[4]" valueReference="1104" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 379 --><ScalarVariable name="frame.uy[5]" valueReference="1105" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 380 --><ScalarVariable name="frame.uy[6]" valueReference="1106" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 381 --><ScalarVariable name="frame.uy[7]" valueReference="1107" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 382 --><ScalarVariable name="frame.uy[8]" valueReference="1108" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 383 --><ScalarVariable name="frame.uy[9]" valueReference="1109" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 384 --><ScalarVariable name="frame.uy[10]" valueReference="1110" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 385 --><ScalarVariable name="frame.uy[11]" valueReference="1111" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 386 --><ScalarVariable name="frame.uy[12]" valueReference="1112" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 387 --><ScalarVariable name="frame.uy[13]" valueReference="1113" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 388 --><ScalarVariable name="frame.uy[14]" valueReference="1114" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 389 --><ScalarVariable name="frame.uy[15]" valueReference="1115" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 390 --><ScalarVariable name="frame.uy[16]" valueReference="1116" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 391 --><ScalarVariable name="frame.uy[17]" valueReference="1117" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 392 --><ScalarVariable name="frame.uy[18]" valueReference="1118" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 393 --><ScalarVariable name="frame.uy[19]" valueReference="1119" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 394 --><ScalarVariable name="frame.uy[20]" valueReference="1120" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 395 --><ScalarVariable name="frame.uy[21]" valueReference="1121" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 396 --><ScalarVariable name="frame.uy[22]" valueReference="1122" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 397 --><ScalarVariable name="frame.uy[23]" valueReference="1123" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 398 --><ScalarVariable name="frame.uy[24]" valueReference="1124" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 399 --><ScalarVariable name="frame.uy[25]" valueReference="1125" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 400 --><ScalarVariable name="frame.uy[26]" valueReference="1126" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 401 --><ScalarVariable name="frame.uy[27]" valueReference="1127" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 402 --><ScalarVariable name="frame.uy[28]" valueReference="1128" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 403 --><ScalarVariable name="frame.uy[29]" valueReference="1129" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 404 --><ScalarVariable name="frame.uy[30]" valueReference="1130" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 405 --><ScalarVariable name="frame.uy[31]" valueReference="1131" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 406 --><ScalarVariable name="frame.uy[32]" valueReference="1132" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 407 --><ScalarVariable name="frame.uy[33]" valueReference="1133" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 408 --><ScalarVariable name="frame.uy[34]" valueReference="1134" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 409 --><ScalarVariable name="frame.uy[35]" valueReference="1135" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 410 --><ScalarVariable name="frame.uy[36]" valueReference="1136" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 411 --><ScalarVariable name="frame.uy[37]" valueReference="1137" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 412 --><ScalarVariable name="frame.uy[38]" valueReference="1138" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 413 --><ScalarVariable name="frame.uy[39]" valueReference="1139" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 414 --><ScalarVariable name="frame.uy[40]" valueReference="1140" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 415 --><ScalarVariable name="frame.uy[41]" valueReference="1141" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 416 --><ScalarVariable name="frame.uy[42]" valueReference="1142" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 417 --><ScalarVariable name="frame.uy[43]" valueReference="1143" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 418 --><ScalarVariable name="frame.uy[44]" valueReference="1144" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 419 --><ScalarVariable name="frame.uy[45]" valueReference="1145" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 420 --><ScalarVariable name="frame.uy[46]" valueReference="1146" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 421 --><ScalarVariable name="frame.uy[47]" valueReference="1147" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 422 --><ScalarVariable name="frame.uy[48]" valueReference="1148" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 423 --><ScalarVariable name="frame.uy[49]" valueReference="1149" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 424 --><ScalarVariable name="frame.uy[50]" valueReference="1150" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 425 --><ScalarVariable name="frame.uy[51]" valueReference="1151" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 426 --><ScalarVariable name="frame.uy[52]" valueReference="1152" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 427 --><ScalarVariable name="frame.uy[53]" valueReference="1153" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 428 --><ScalarVariable name="frame.uy[54]" valueReference="1154" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 429 --><ScalarVariable name="frame.uy[55]" valueReference="1155" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 430 --><ScalarVariable name="frame.uy[56]" valueReference="1156" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 431 --><ScalarVariable name="frame.uy[57]" valueReference="1157" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 432 --><ScalarVariable name="frame.uy[58]" valueReference="1158" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 433 --><ScalarVariable name="frame.uy[59]" valueReference="1159" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 434 --><ScalarVariable name="frame.uy[60]" valueReference="1160" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 435 --><ScalarVariable name="frame.uy[61]" valueReference="1161" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 436 --><ScalarVariable name="frame.uy[62]" valueReference="1162" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 437 --><ScalarVariable name="frame.uy[63]" valueReference="1163" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 438 --><ScalarVariable name="frame.uy[64]" valueReference="1164" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 439 --><ScalarVariable name="frame.uy[65]" valueReference="1165" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 440 --><ScalarVariable name="frame.uy[66]" valueReference="1166" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 441 --><ScalarVariable name="frame.uy[67]" valueReference="1167" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 442 --><ScalarVariable name="frame.uy[68]" valueReference="1168" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 443 --><ScalarVariable name="frame.uy[69]" valueReference="1169" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 444 --><ScalarVariable name="frame.uy[70]" valueReference="1170" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 445 --><ScalarVariable name="frame.uy[71]" valueReference="1171" causality="output" variability="continuous" description="Elastic displacement along Y of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 446 --><ScalarVariable name="frame.uz[1]" valueReference="1201" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 447 --><ScalarVariable name="frame.uz[2]" valueReference="1202" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 448 --><ScalarVariable name="frame.uz[3]" valueReference="1203" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 449 --><ScalarVariable name="frame.uz[4]" valueReference="1204" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 450 --><ScalarVariable name="frame.uz[5]" valueReference="1205" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 451 --><ScalarVariable name="frame.uz[6]" valueReference="1206" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 452 --><ScalarVariable name="frame.uz[7]" valueReference="1207" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 453 --><ScalarVariable name="frame.uz[8]" valueReference="1208" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 454 --><ScalarVariable name="frame.uz[9]" valueReference="1209" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 455 --><ScalarVariable name="frame.uz[10]" valueReference="1210" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 456 --><ScalarVariable name="frame.uz[11]" valueReference="1211" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 457 --><ScalarVariable name="frame.uz[12]" valueReference="1212" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 458 --><ScalarVariable name="frame.uz[13]" valueReference="1213" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 459 --><ScalarVariable name="frame.uz[14]" valueReference="1214" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 460 --><ScalarVariable name="frame.uz[15]" valueReference="1215" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 461 --><ScalarVariable name="frame.uz[16]" valueReference="1216" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 462 --><ScalarVariable name="frame.uz[17]" valueReference="1217" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 463 --><ScalarVariable name="frame.uz[18]" valueReference="1218" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 464 --><ScalarVariable name="frame.uz[19]" valueReference="1219" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 465 --><ScalarVariable name="frame.uz[20]" valueReference="1220" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 466 --><ScalarVariable name="frame.uz[21]" valueReference="1221" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 467 --><ScalarVariable name="frame.uz[22]" valueReference="1222" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 468 --><ScalarVariable name="frame.uz[23]" valueReference="1223" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 469 --><ScalarVariable name="frame.uz[24]" valueReference="1224" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 470 --><ScalarVariable name="frame.uz[25]" valueReference="1225" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 471 --><ScalarVariable name="frame.uz[26]" valueReference="1226" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 472 --><ScalarVariable name="frame.uz[27]" valueReference="1227" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 473 --><ScalarVariable name="frame.uz[28]" valueReference="1228" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 474 --><ScalarVariable name="frame.uz[29]" valueReference="1229" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 475 --><ScalarVariable name="frame.uz[30]" valueReference="1230" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 476 --><ScalarVariable name="frame.uz[31]" valueReference="1231" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 477 --><ScalarVariable name="frame.uz[32]" valueReference="1232" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 478 --><ScalarVariable name="frame.uz[33]" valueReference="1233" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 479 --><ScalarVariable name="frame.uz[34]" valueReference="1234" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 480 --><ScalarVariable name="frame.uz[35]" valueReference="1235" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 481 --><ScalarVariable name="frame.uz[36]" valueReference="1236" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 482 --><ScalarVariable name="frame.uz[37]" valueReference="1237" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 483 --><ScalarVariable name="frame.uz[38]" valueReference="1238" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 484 --><ScalarVariable name="frame.uz[39]" valueReference="1239" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 485 --><ScalarVariable name="frame.uz[40]" valueReference="1240" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 486 --><ScalarVariable name="frame.uz[41]" valueReference="1241" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 487 --><ScalarVariable name="frame.uz[42]" valueReference="1242" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 488 --><ScalarVariable name="frame.uz[43]" valueReference="1243" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 489 --><ScalarVariable name="frame.uz[44]" valueReference="1244" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 490 --><ScalarVariable name="frame.uz[45]" valueReference="1245" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 491 --><ScalarVariable name="frame.uz[46]" valueReference="1246" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 492 --><ScalarVariable name="frame.uz[47]" valueReference="1247" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 493 --><ScalarVariable name="frame.uz[48]" valueReference="1248" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 494 --><ScalarVariable name="frame.uz[49]" valueReference="1249" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 495 --><ScalarVariable name="frame.uz[50]" valueReference="1250" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 496 --><ScalarVariable name="frame.uz[51]" valueReference="1251" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 497 --><ScalarVariable name="frame.uz[52]" valueReference="1252" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 498 --><ScalarVariable name="frame.uz[53]" valueReference="1253" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 499 --><ScalarVariable name="frame.uz[54]" valueReference="1254" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 500 --><ScalarVariable name="frame.uz[55]" valueReference="1255" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 501 --><ScalarVariable name="frame.uz[56]" valueReference="1256" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 502 --><ScalarVariable name="frame.uz[57]" valueReference="1257" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 503 --><ScalarVariable name="frame.uz[58]" valueReference="1258" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 504 --><ScalarVariable name="frame.uz[59]" valueReference="1259" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 505 --><ScalarVariable name="frame.uz[60]" valueReference="1260" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 506 --><ScalarVariable name="frame.uz[61]" valueReference="1261" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 507 --><ScalarVariable name="frame.uz[62]" valueReference="1262" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 508 --><ScalarVariable name="frame.uz[63]" valueReference="1263" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 509 --><ScalarVariable name="frame.uz[64]" valueReference="1264" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 510 --><ScalarVariable name="frame.uz[65]" valueReference="1265" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 511 --><ScalarVariable name="frame.uz[66]" valueReference="1266" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 512 --><ScalarVariable name="frame.uz[67]" valueReference="1267" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 513 --><ScalarVariable name="frame.uz[68]" valueReference="1268" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 514 --><ScalarVariable name="frame.uz[69]" valueReference="1269" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 515 --><ScalarVariable name="frame.uz[70]" valueReference="1270" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 516 --><ScalarVariable name="frame.uz[71]" valueReference="1271" causality="output" variability="continuous" description="Elastic displacement along Z of frame station k; stations k = 1 (left base), 21 (left corner), 36 (mid-span), 51 (right corner), 71 (right base)">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
