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
    <!-- 35 --><ScalarVariable name="trolley.driveMass" valueReference="62" causality="parameter" variability="fixed" description="Inertia of the trolley drive's wheels, gearbox and motor reflected to its travel (CraneDriveTrain's trolley.reflectedMass), carried with the trolley in trolley.mode = 4">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="gantry.mode" valueReference="35" causality="parameter" variability="fixed" description="Gantry motion mode: 0 none, 1 trapezoid, 2 constant speed then stop, 3 input (acceleration), 4 force (gantry.forceIn drives the gantry)">
      <Integer min="0" max="4" start="1"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="gantry.y0" valueReference="36" causality="parameter" variability="fixed" description="Gantry profile: Start position along the rails">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="gantry.y1" valueReference="37" causality="parameter" variability="fixed" description="Gantry profile: End position along the rails">
      <Real unit="m" start="9.6"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="gantry.vmax" valueReference="38" causality="parameter" variability="fixed" description="Gantry profile: Cruise speed">
      <Real unit="m/s" start="1.2"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="gantry.accel" valueReference="39" causality="parameter" variability="fixed" description="Gantry profile: Acceleration">
      <Real unit="m/s2" start="0.3"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="gantry.decel" valueReference="40" causality="parameter" variability="fixed" description="Gantry profile: Deceleration">
      <Real unit="m/s2" start="0.3"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="gantry.tStart" valueReference="41" causality="parameter" variability="fixed" description="Gantry profile: Start time">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="gantry.driveMass" valueReference="63" causality="parameter" variability="fixed" description="Inertia of the gantry drives' wheels, gearboxes and motors reflected to its travel (CraneDriveTrain's gantry.reflectedMass), carried with the gantry in gantry.mode = 4">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="payload.mass" valueReference="42" causality="parameter" variability="fixed" description="Payload mass; 0 = no payload">
      <Real unit="kg" min="0" start="400"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="payload.model" valueReference="43" causality="parameter" variability="fixed" description="Payload equations: 0 nonlinear, 1 linear">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="payload.theta0X" valueReference="44" causality="parameter" variability="fixed" description="Initial swing angle towards +X">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="payload.theta0Y" valueReference="45" causality="parameter" variability="fixed" description="Initial swing angle towards +Y">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="payload.omega0X" valueReference="46" causality="parameter" variability="fixed" description="Initial swing rate about the X swing">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="payload.omega0Y" valueReference="47" causality="parameter" variability="fixed" description="Initial swing rate about the Y swing">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="hoist.mode" valueReference="48" causality="parameter" variability="fixed" description="Hoist mode: 0 constant rate (length0 + rate0 t), 1 input (acceleration), 2 force (hoist.forceIn drives the cable)">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="hoist.length0" valueReference="49" causality="parameter" variability="fixed" description="Cable length at t = 0">
      <Real unit="m" start="5"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="hoist.rate0" valueReference="50" causality="parameter" variability="fixed" description="Cable length rate of the constant-rate mode">
      <Real unit="m/s" start="-0.05"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="hoist.minLength" valueReference="51" causality="parameter" variability="fixed" description="Cable length at which the hoist stops">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="hoist.driveMass" valueReference="61" causality="parameter" variability="fixed" description="Inertia of the hoist's drum, gearbox and motor reflected to the rope (CraneDriveTrain's hoist.reflectedMass), carried with the payload in hoist.mode = 2">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="options.planar" valueReference="52" causality="parameter" variability="fixed" description="The 2D frame: out-of-plane DOFs restrained">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="options.convectiveTerms" valueReference="53" causality="parameter" variability="fixed" description="Include the convective terms of the moving contact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="options.gantryInertia" valueReference="54" causality="parameter" variability="fixed" description="Include the gantry&apos;s inertial load">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="options.selfWeight" valueReference="55" causality="parameter" variability="fixed" description="Include the frame&apos;s self weight">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="options.initialEquilibrium" valueReference="56" causality="parameter" variability="fixed" description="Start from static equilibrium">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="solver.dt" valueReference="57" causality="parameter" variability="fixed" description="Internal time step">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="solver.maxIterations" valueReference="58" causality="parameter" variability="fixed" description="Coupling iterations per internal step">
      <Integer min="1" max="1000" start="20"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="solver.tolerance" valueReference="59" causality="parameter" variability="fixed" description="Relative convergence tolerance of the coupling iteration">
      <Real start="1e-10"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="solver.rhoInf" valueReference="60" causality="parameter" variability="fixed" description="Spectral radius at infinite frequency of the generalized-alpha integrator (1 = Newmark average acceleration, no numerical damping; lower damps the unresolved high modes after forcing jumps)">
      <Real min="0" max="1" start="0.9"/>
    </ScalarVariable>
    <!-- 64 --><ScalarVariable name="frame.nDof" valueReference="101" causality="calculatedParameter" variability="fixed" initial="calculated" description="Free structural degrees of freedom">
      <Integer/>
    </ScalarVariable>
    <!-- 65 --><ScalarVariable name="frame.f1" valueReference="102" causality="calculatedParameter" variability="fixed" initial="calculated" description="Lowest natural frequency of the bare frame">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 66 --><ScalarVariable name="frame.f2" valueReference="103" causality="calculatedParameter" variability="fixed" initial="calculated" description="Second natural frequency of the bare frame">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 67 --><ScalarVariable name="damping.alphaM" valueReference="104" causality="calculatedParameter" variability="fixed" initial="calculated" description="Rayleigh mass coefficient">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- 68 --><ScalarVariable name="damping.betaK" valueReference="105" causality="calculatedParameter" variability="fixed" initial="calculated" description="Rayleigh stiffness coefficient">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 69 --><ScalarVariable name="static.midspanZ" valueReference="106" causality="calculatedParameter" variability="fixed" initial="calculated" description="Static mid-span deflection with trolley and payload at mid-span">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 70 --><ScalarVariable name="trolley.accelerationIn" valueReference="201" causality="input" variability="continuous" description="Trolley acceleration (trolley.mode = 3)">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 71 --><ScalarVariable name="gantry.accelerationIn" valueReference="202" causality="input" variability="continuous" description="Gantry acceleration (gantry.mode = 3)">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 72 --><ScalarVariable name="hoist.accelerationIn" valueReference="203" causality="input" variability="continuous" description="Cable length acceleration (hoist.mode = 1)">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 73 --><ScalarVariable name="hoist.forceIn" valueReference="204" causality="input" variability="continuous" description="Rope pull of the hoist drive on the cable (hoist.mode = 2): positive holds the payload up, payload.mass g holds it at rest; the start value holds the default 400 kg">
      <Real unit="N" start="3924"/>
    </ScalarVariable>
    <!-- 74 --><ScalarVariable name="trolley.forceIn" valueReference="205" causality="input" variability="continuous" description="Drive force on the trolley along +X of the beam (trolley.mode = 4): the trolley moves under it, the cable's pull and the frame's motion">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 75 --><ScalarVariable name="gantry.forceIn" valueReference="206" causality="input" variability="continuous" description="Drive force on the gantry along +Y of the rails (gantry.mode = 4): the whole portal with trolley and payload moves under it">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 76 --><ScalarVariable name="midspan.x" valueReference="301" causality="output" variability="continuous" description="Displacement of the mid-span point C_P along X">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 77 --><ScalarVariable name="midspan.y" valueReference="302" causality="output" variability="continuous" description="Displacement of C_P along Y">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 78 --><ScalarVariable name="midspan.z" valueReference="303" causality="output" variability="continuous" description="Displacement of C_P along Z (up)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 79 --><ScalarVariable name="midspan.moment" valueReference="304" causality="output" variability="continuous" description="Vertical-plane bending moment at C_P, sagging positive">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 80 --><ScalarVariable name="midspan.lateralMoment" valueReference="305" causality="output" variability="continuous" description="Lateral-plane bending moment at C_P">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 81 --><ScalarVariable name="midspan.axialForce" valueReference="306" causality="output" variability="continuous" description="Axial force at C_P, tension positive">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 82 --><ScalarVariable name="midspan.stress" valueReference="307" causality="output" variability="continuous" description="Combined normal stress at C_P">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- 83 --><ScalarVariable name="trolley.s" valueReference="308" causality="output" variability="continuous" description="Trolley position along the beam">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 84 --><ScalarVariable name="trolley.v" valueReference="309" causality="output" variability="continuous" description="Trolley speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 85 --><ScalarVariable name="trolley.a" valueReference="310" causality="output" variability="continuous" description="Trolley acceleration">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 86 --><ScalarVariable name="gantry.y" valueReference="311" causality="output" variability="continuous" description="Gantry position along the rails">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 87 --><ScalarVariable name="gantry.v" valueReference="312" causality="output" variability="continuous" description="Gantry speed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 88 --><ScalarVariable name="gantry.a" valueReference="313" causality="output" variability="continuous" description="Gantry acceleration">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 89 --><ScalarVariable name="hoist.length" valueReference="314" causality="output" variability="continuous" description="Cable length">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 90 --><ScalarVariable name="hoist.rate" valueReference="315" causality="output" variability="continuous" description="Cable length rate">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 91 --><ScalarVariable name="hoist.acceleration" valueReference="316" causality="output" variability="continuous" description="Cable length acceleration">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 92 --><ScalarVariable name="hoist.liftSpeed" valueReference="351" causality="output" variability="continuous" description="Hoisting speed of the payload's cable, positive hoisting up: -hoist.rate (the velocity of the hoist's mechanical port, whose force is hoist.forceIn; hoist.power is their product)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 93 --><ScalarVariable name="payload.thetaX" valueReference="317" causality="output" variability="continuous" description="Swing angle from the vertical towards +X">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 94 --><ScalarVariable name="payload.thetaY" valueReference="318" causality="output" variability="continuous" description="Swing angle from the vertical towards +Y">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 95 --><ScalarVariable name="payload.x" valueReference="319" causality="output" variability="continuous" description="Payload position X (ground frame)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 96 --><ScalarVariable name="payload.y" valueReference="320" causality="output" variability="continuous" description="Payload position Y (ground frame)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 97 --><ScalarVariable name="payload.z" valueReference="321" causality="output" variability="continuous" description="Payload position Z (ground frame)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 98 --><ScalarVariable name="cable.tension" valueReference="322" causality="output" variability="continuous" description="Cable tension">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 99 --><ScalarVariable name="contact.fx" valueReference="323" causality="output" variability="continuous" description="Force of trolley and cable on the beam, X">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 100 --><ScalarVariable name="contact.fy" valueReference="324" causality="output" variability="continuous" description="Force of trolley and cable on the beam, Y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 101 --><ScalarVariable name="contact.fz" valueReference="325" causality="output" variability="continuous" description="Force of trolley and cable on the beam, Z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 102 --><ScalarVariable name="drive.trolleyForce" valueReference="326" causality="output" variability="continuous" description="Force the trolley drive must deliver">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 103 --><ScalarVariable name="drive.gantryForce" valueReference="327" causality="output" variability="continuous" description="Force the gantry drive must deliver">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 104 --><ScalarVariable name="drive.hoistForce" valueReference="328" causality="output" variability="continuous" description="Force the hoist must deliver">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 105 --><ScalarVariable name="base.Rx" valueReference="329" causality="output" variability="continuous" description="Sum of both base reactions, X">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 106 --><ScalarVariable name="base.Ry" valueReference="330" causality="output" variability="continuous" description="Sum of both base reactions, Y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 107 --><ScalarVariable name="base.Rz" valueReference="331" causality="output" variability="continuous" description="Sum of both base reactions, Z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 108 --><ScalarVariable name="max.midspanZ" valueReference="332" causality="output" variability="continuous" description="Running maximum of |midspan.z| since t = 0">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 109 --><ScalarVariable name="max.swing" valueReference="333" causality="output" variability="continuous" description="Running maximum swing angle since t = 0">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 110 --><ScalarVariable name="max.tension" valueReference="334" causality="output" variability="continuous" description="Running maximum of the cable tension since t = 0">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 111 --><ScalarVariable name="max.stress" valueReference="335" causality="output" variability="continuous" description="Running maximum of |midspan.stress| since t = 0">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- 112 --><ScalarVariable name="trolley.power" valueReference="341" causality="output" variability="continuous" description="Mechanical power the trolley drive delivers: the force along the deformed beam times the trolley's speed along it">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 113 --><ScalarVariable name="gantry.power" valueReference="342" causality="output" variability="continuous" description="Mechanical power the gantry drive delivers: drive.gantryForce times gantry.v">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 114 --><ScalarVariable name="hoist.power" valueReference="343" causality="output" variability="continuous" description="Mechanical power the hoist delivers to the cable: cable.tension times the hoisting speed (-hoist.rate), positive while hoisting up">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 115 --><ScalarVariable name="trolley.work" valueReference="344" causality="output" variability="continuous" description="Work of the trolley drive since t = 0 (trolley.power integrated over every internal step)">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 116 --><ScalarVariable name="gantry.work" valueReference="345" causality="output" variability="continuous" description="Work of the gantry drive since t = 0">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 117 --><ScalarVariable name="hoist.work" valueReference="346" causality="output" variability="continuous" description="Work of the hoist since t = 0">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 118 --><ScalarVariable name="energy.kinetic" valueReference="347" causality="output" variability="continuous" description="Kinetic energy of frame, trolley and payload in the ground frame">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 119 --><ScalarVariable name="energy.strain" valueReference="348" causality="output" variability="continuous" description="Strain energy of the frame, 1/2 q^T K q">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 120 --><ScalarVariable name="energy.potential" valueReference="349" causality="output" variability="continuous" description="Gravity potential of trolley and payload (and of the frame with options.selfWeight) relative to t = 0">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 121 --><ScalarVariable name="energy.dissipated" valueReference="350" causality="output" variability="continuous" description="Work of the Rayleigh damping since t = 0; drive work = change of kinetic + strain + potential + dissipated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 122 --><ScalarVariable name="flag.slackCable" valueReference="336" causality="output" variability="discrete" description="Alarm: the cable went slack">
      <Boolean/>
    </ScalarVariable>
    <!-- 123 --><ScalarVariable name="flag.endStop" valueReference="337" causality="output" variability="discrete" description="Alarm: a drive reached an end stop">
      <Boolean/>
    </ScalarVariable>
    <!-- 124 --><ScalarVariable name="flag.notConverged" valueReference="338" causality="output" variability="discrete" description="Alarm: the coupling iteration did not converge">
      <Boolean/>
    </ScalarVariable>
    <!-- 125 --><ScalarVariable name="flag.minLength" valueReference="339" causality="output" variability="discrete" description="Alarm: the cable reached hoist.minLength">
      <Boolean/>
    </ScalarVariable>
    <!-- 126 --><ScalarVariable name="flag.coarseStep" valueReference="340" causality="output" variability="discrete" description="Alarm: solver.dt exceeds a tenth of the payload's swing period">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
