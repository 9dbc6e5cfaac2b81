<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="CraneDriveController"
  guid="@GUID@"
  description="Drives of a gantry crane: per axis a move profile, an input shaper (ZV / ZVD on sqrt(g / r)), PI speed control with load compensation, a first-order drive lag and a force limit; acceleration commands out for GantryCrane.fmu"
  generationTool="crane-drive-controller-fmu build.rs"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="CraneDriveController"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="false"
    canSerializeFMUstate="false"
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
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: refused calls and failed steps, with the reason (always logged)"/>
    <Category name="logEvents" description="Model events"/>
    <Category name="logCalls" description="Every FMI call (only when named, or with logAll)"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="30.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="g" valueReference="1" causality="parameter" variability="fixed" description="Gravity (for the pendulum frequency sqrt(g / r))">
      <Real unit="m/s2" min="0.1" max="100.0" start="9.81"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="shaper.type" valueReference="2" causality="parameter" variability="fixed" description="Input shaper on the speed reference: 0 none, 1 ZV (zero vibration), 2 ZVD (zero vibration and derivative)">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="shaper.damping" valueReference="3" causality="parameter" variability="fixed" description="Damping ratio the shaper is designed for">
      <Real min="0.0" max="0.9" start="0.0"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="controller.dt" valueReference="4" causality="parameter" variability="fixed" description="Internal step of the controller (each communication step is split into equal steps no longer than this)">
      <Real unit="s" min="1e-6" max="0.1" start="0.001"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="brake.restSpeed" valueReference="5" causality="parameter" variability="fixed" description="An axis whose reference is at rest and whose measured speed stays below this for brake.delay gets its holding brake commanded (its brake output turns 1)">
      <Real unit="m/s" min="0.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="brake.delay" valueReference="6" causality="parameter" variability="fixed" description="How long an axis must be at rest (reference at rest, speed below brake.restSpeed) before its brake is commanded">
      <Real unit="s" min="0.0" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="trolley.distance" valueReference="10" causality="parameter" variability="fixed" description="Move distance of the trolley (along the top beam, the crane's trolley.*); 0 = hold position">
      <Real unit="m" min="-1000.0" max="1000.0" start="12.0"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="trolley.vmax" valueReference="11" causality="parameter" variability="fixed" description="Cruise speed of the move profile">
      <Real unit="m/s" min="0.001" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="trolley.amax" valueReference="12" causality="parameter" variability="fixed" description="Acceleration and deceleration of the move profile">
      <Real unit="m/s2" min="0.001" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="trolley.tStart" valueReference="13" causality="parameter" variability="fixed" description="Start time of the move">
      <Real unit="s" min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="trolley.tReturn" valueReference="22" causality="parameter" variability="fixed" description="Start of the move back by -trolley.distance (a work cycle: out and back); 0 for none, else at least the end of the move out">
      <Real unit="s" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="trolley.mass" valueReference="14" causality="parameter" variability="fixed" description="Mass the drive moves rigidly: the crane's trolley.mass for the trolley; frame + trolley for the gantry. The payload acts through the cable (loadForce)">
      <Real unit="kg" min="0.1" max="10000000.0" start="10.0"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="trolley.kp" valueReference="15" causality="parameter" variability="fixed" description="Proportional gain of the speed controller (acceleration per unit speed error)">
      <Real unit="1/s" min="0.0" max="1000.0" start="4.0"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="trolley.kpos" valueReference="19" causality="parameter" variability="fixed" description="Gain of the outer position loop (speed reference correction per unit position error against the shaped position reference; 0 = pure speed control)">
      <Real unit="1/s" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="trolley.ki" valueReference="16" causality="parameter" variability="fixed" description="Integral gain of the speed controller">
      <Real unit="1/s2" min="0.0" max="10000.0" start="4.0"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="trolley.tau" valueReference="17" causality="parameter" variability="fixed" description="Time constant of the first-order drive lag (0 = none)">
      <Real unit="s" min="0.0" max="10.0" start="0.05"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="trolley.forceMax" valueReference="18" causality="parameter" variability="fixed" description="Force limit of the drive">
      <Real unit="N" min="0.001" max="1000000000.0" start="2000.0"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="trolley.sMeasured" valueReference="20" causality="input" variability="continuous" description="Measured position (connect the crane's trolley.s)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="trolley.vMeasured" valueReference="21" causality="input" variability="continuous" description="Measured speed (connect the crane's trolley.v)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="trolley.accelerationCmd" valueReference="30" causality="output" variability="continuous" description="Acceleration command (connect to the crane's trolley.accelerationIn): (driveForce - loadForce) / mass">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="trolley.driveForce" valueReference="31" causality="output" variability="continuous" description="Drive force, after the lag and the limit">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="trolley.loadForce" valueReference="32" causality="output" variability="continuous" description="Load on the drive over the last step: -F e_X, the cable's pull on the trolley against +X">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="trolley.forceDemand" valueReference="33" causality="output" variability="continuous" description="Force the speed controller demands, before the limit">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="trolley.sReference" valueReference="34" causality="output" variability="continuous" description="Shaped position reference (start position + shaped profile)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="trolley.vReference" valueReference="35" causality="output" variability="continuous" description="Shaped speed reference">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="trolley.vProfile" valueReference="36" causality="output" variability="continuous" description="Speed profile before shaping">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="trolley.limited" valueReference="37" causality="output" variability="discrete" description="The force limit binds (the demand exceeds forceMax)">
      <Boolean/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="trolley.brake" valueReference="39" causality="output" variability="continuous" description="Holding brake command for the drive train's trolley.brake: 1 engaged (the axis has been at rest for brake.delay with its reference at rest, or the emergency stop is on), 0 released (as soon as its reference moves)">
      <Real/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="gantry.distance" valueReference="50" causality="parameter" variability="fixed" description="Move distance of the gantry (along the rails, the crane's gantry.*); 0 = hold position">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="gantry.vmax" valueReference="51" causality="parameter" variability="fixed" description="Cruise speed of the move profile">
      <Real unit="m/s" min="0.001" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="gantry.amax" valueReference="52" causality="parameter" variability="fixed" description="Acceleration and deceleration of the move profile">
      <Real unit="m/s2" min="0.001" max="100.0" start="0.25"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="gantry.tStart" valueReference="53" causality="parameter" variability="fixed" description="Start time of the move">
      <Real unit="s" min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="gantry.tReturn" valueReference="38" causality="parameter" variability="fixed" description="Start of the move back by -gantry.distance (a work cycle: out and back); 0 for none, else at least the end of the move out">
      <Real unit="s" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="gantry.mass" valueReference="54" causality="parameter" variability="fixed" description="Mass the drive moves rigidly: the crane's trolley.mass for the trolley; frame + trolley for the gantry. The payload acts through the cable (loadForce)">
      <Real unit="kg" min="0.1" max="10000000.0" start="800.0"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="gantry.kp" valueReference="55" causality="parameter" variability="fixed" description="Proportional gain of the speed controller (acceleration per unit speed error)">
      <Real unit="1/s" min="0.0" max="1000.0" start="4.0"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="gantry.kpos" valueReference="59" causality="parameter" variability="fixed" description="Gain of the outer position loop (speed reference correction per unit position error against the shaped position reference; 0 = pure speed control)">
      <Real unit="1/s" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="gantry.ki" valueReference="56" causality="parameter" variability="fixed" description="Integral gain of the speed controller">
      <Real unit="1/s2" min="0.0" max="10000.0" start="4.0"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="gantry.tau" valueReference="57" causality="parameter" variability="fixed" description="Time constant of the first-order drive lag (0 = none)">
      <Real unit="s" min="0.0" max="10.0" start="0.05"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="gantry.forceMax" valueReference="58" causality="parameter" variability="fixed" description="Force limit of the drive">
      <Real unit="N" min="0.001" max="1000000000.0" start="20000.0"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="gantry.sMeasured" valueReference="60" causality="input" variability="continuous" description="Measured position (connect the crane's gantry.y)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="gantry.vMeasured" valueReference="61" causality="input" variability="continuous" description="Measured speed (connect the crane's gantry.v)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="gantry.accelerationCmd" valueReference="70" causality="output" variability="continuous" description="Acceleration command (connect to the crane's gantry.accelerationIn): (driveForce - loadForce) / mass">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="gantry.driveForce" valueReference="71" causality="output" variability="continuous" description="Drive force, after the lag and the limit">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="gantry.loadForce" valueReference="72" causality="output" variability="continuous" description="Load on the drive over the last step: -F e_Y, the cable's pull on the gantry against +Y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="gantry.forceDemand" valueReference="73" causality="output" variability="continuous" description="Force the speed controller demands, before the limit">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="gantry.sReference" valueReference="74" causality="output" variability="continuous" description="Shaped position reference (start position + shaped profile)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="gantry.vReference" valueReference="75" causality="output" variability="continuous" description="Shaped speed reference">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="gantry.vProfile" valueReference="76" causality="output" variability="continuous" description="Speed profile before shaping">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="gantry.limited" valueReference="77" causality="output" variability="discrete" description="The force limit binds (the demand exceeds forceMax)">
      <Boolean/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="gantry.brake" valueReference="78" causality="output" variability="continuous" description="Holding brake command for the drive train's gantry.brake: 1 engaged (the axis has been at rest for brake.delay with its reference at rest, or the emergency stop is on), 0 released (as soon as its reference moves)">
      <Real/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="hoist.length" valueReference="90" causality="input" variability="continuous" description="Measured cable length (connect the crane's hoist.length): the hoist axis's position, growing when lowering; the shaper is designed at its value at fmi2ExitInitializationMode">
      <Real unit="m" min="0.01" max="10000.0" start="5.0"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="shaper.period" valueReference="91" causality="output" variability="continuous" description="Pendulum period 2 pi / omega_d the shaper works with now (with shaper.tracking = 1 at the hoist's reference length, else at the length at initialization)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="shaper.duration" valueReference="92" causality="output" variability="continuous" description="Delay the shaper adds to a move now (its last impulse's delay: with shaper.tracking = 1 and a hoist move it varies with the cable length)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="cable.tension" valueReference="93" causality="input" variability="continuous" description="Cable tension F (connect the crane's cable.tension); with the swing angles it gives the cable's pull on the trolley, the load the drives work against">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="payload.thetaX" valueReference="94" causality="input" variability="continuous" description="Swing angle towards +X (connect the crane's payload.thetaX)">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="payload.thetaY" valueReference="95" causality="input" variability="continuous" description="Swing angle towards +Y (connect the crane's payload.thetaY)">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="emergencyStop" valueReference="7" causality="input" variability="discrete" description="Emergency stop, latched when it first reads true: every axis's speed demand goes to zero (the drive brakes it to rest within its force limit, the load still compensated) and every brake output turns 1; the moves are abandoned until the controller is reset">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="shaper.tracking" valueReference="96" causality="parameter" variability="fixed" description="How the shaper follows the cable length while the hoist moves: 0 its delays are those of the length at fmi2ExitInitializationMode; 1 its impulses are placed in the pendulum's phase along the hoist's reference length (delay i pi / omega_d(r(t)) integrated over the move), the same as 0 when the hoist does not move">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="hoist.distance" valueReference="100" causality="parameter" variability="fixed" description="Change of cable length of the hoist's move (positive lowers the payload, negative hoists it up; the crane's hoist.length grows when lowering); 0 = hold the length. The length must stay at least 0.01 m">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="hoist.vmax" valueReference="101" causality="parameter" variability="fixed" description="Cruise speed of the hoist's move profile">
      <Real unit="m/s" min="0.001" max="100.0" start="0.25"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="hoist.amax" valueReference="102" causality="parameter" variability="fixed" description="Acceleration and deceleration of the hoist's move profile">
      <Real unit="m/s2" min="0.001" max="100.0" start="0.25"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="hoist.tStart" valueReference="103" causality="parameter" variability="fixed" description="Start time of the hoist's move">
      <Real unit="s" min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="hoist.tReturn" valueReference="113" causality="parameter" variability="fixed" description="Start of the move back by -hoist.distance (a work cycle: out and back); 0 for none, else at least the end of the move out">
      <Real unit="s" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 64 --><ScalarVariable name="hoist.mass" valueReference="104" causality="parameter" variability="fixed" description="Mass the hoist moves along the cable: the crane's payload.mass (the crane's hoist has no drum inertia: its drive force is the cable tension)">
      <Real unit="kg" min="0.1" max="10000000.0" start="400.0"/>
    </ScalarVariable>
    <!-- 65 --><ScalarVariable name="hoist.kp" valueReference="105" causality="parameter" variability="fixed" description="Proportional gain of the hoist's speed controller (acceleration per unit speed error)">
      <Real unit="1/s" min="0.0" max="1000.0" start="4.0"/>
    </ScalarVariable>
    <!-- 66 --><ScalarVariable name="hoist.ki" valueReference="106" causality="parameter" variability="fixed" description="Integral gain of the hoist's speed controller">
      <Real unit="1/s2" min="0.0" max="10000.0" start="4.0"/>
    </ScalarVariable>
    <!-- 67 --><ScalarVariable name="hoist.tau" valueReference="107" causality="parameter" variability="fixed" description="Time constant of the hoist drive's first-order lag (0 = none)">
      <Real unit="s" min="0.0" max="10.0" start="0.05"/>
    </ScalarVariable>
    <!-- 68 --><ScalarVariable name="hoist.forceMax" valueReference="108" causality="parameter" variability="fixed" description="Force limit of the hoist drive (on the rope force, which must also hold the payload's weight)">
      <Real unit="N" min="0.001" max="1000000000.0" start="10000.0"/>
    </ScalarVariable>
    <!-- 69 --><ScalarVariable name="hoist.kpos" valueReference="109" causality="parameter" variability="fixed" description="Gain of the hoist's outer position loop on the cable length (0 = pure speed control)">
      <Real unit="1/s" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 70 --><ScalarVariable name="hoist.tauLoad" valueReference="110" causality="parameter" variability="fixed" description="Time constant of the first-order filter on the hoist's load W (the measured tension carries the frame's vertical acceleration at the trolley, which answers the hoist's command within a communication step: unfiltered or at 0.05 s the loop diverges under a Gauss-Seidel master at h = 0.01 s, at 0.1 s it is stable with a step-to-step ripple; 0 = unfiltered)">
      <Real unit="s" min="0.0" max="10.0" start="0.2"/>
    </ScalarVariable>
    <!-- 71 --><ScalarVariable name="hoist.vMeasured" valueReference="111" causality="input" variability="continuous" description="Measured cable length rate (connect the crane's hoist.rate)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 72 --><ScalarVariable name="hoist.aMeasured" valueReference="112" causality="input" variability="continuous" description="Measured cable length acceleration (connect the crane's hoist.acceleration): with cable.tension it gives the payload's pull W = F + mass r'' the hoist holds">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 73 --><ScalarVariable name="hoist.accelerationCmd" valueReference="120" causality="output" variability="continuous" description="Cable length acceleration command (connect to the crane's hoist.accelerationIn): (loadForce - driveForce) / mass, positive lowering">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 74 --><ScalarVariable name="hoist.driveForce" valueReference="121" causality="output" variability="continuous" description="Rope force of the hoist drive after the lag and the limit, positive pulling the payload up (the crane's drive.hoistForce, the cable tension)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 75 --><ScalarVariable name="hoist.loadForce" valueReference="122" causality="output" variability="continuous" description="Load on the hoist over the last step: W = cable.tension + mass hoist.aMeasured, the payload's pull along the cable with the hoist at rest (m_P g hanging still)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 76 --><ScalarVariable name="hoist.forceDemand" valueReference="123" causality="output" variability="continuous" description="Rope force the hoist's speed controller demands, before the limit">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 77 --><ScalarVariable name="hoist.sReference" valueReference="124" causality="output" variability="continuous" description="Cable length reference (start length + profile; the hoist's move is not shaped)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 78 --><ScalarVariable name="hoist.vReference" valueReference="125" causality="output" variability="continuous" description="Cable length rate reference">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 79 --><ScalarVariable name="hoist.vProfile" valueReference="126" causality="output" variability="continuous" description="Hoist speed profile (the same as vReference: not shaped)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 80 --><ScalarVariable name="hoist.limited" valueReference="127" causality="output" variability="discrete" description="The hoist's force limit binds (the demand exceeds forceMax)">
      <Boolean/>
    </ScalarVariable>
    <!-- 81 --><ScalarVariable name="hoist.brake" valueReference="128" causality="output" variability="continuous" description="Holding brake command for the drive train's hoist.brake: 1 engaged (the axis has been at rest for brake.delay with its reference at rest, or the emergency stop is on), 0 released (as soon as its reference moves)">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
