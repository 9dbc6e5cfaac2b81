<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="CraneDriveTrain"
  guid="@GUID@"
  description="Drive trains of a gantry crane: per axis (trolley, gantry, hoist) an electric motor with a torque-speed envelope and an I2t thermal derating, a gearbox with motoring and regenerating efficiencies, a wheel or drum and a holding brake; turns the controller's torque demands into forces on GantryCrane.fmu and reports power, energy and the inertia reflected to each axis"
  generationTool="crane-drive-train-fmu build.rs"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="CraneDriveTrain"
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: refused calls and failed steps, with the reason (always logged)"/>
    <Category name="logEvents" description="Model events"/>
    <Category name="logCalls" description="Every FMI call (only when named, or with logAll)"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="drivetrain.dt" valueReference="1" causality="parameter" variability="fixed" description="Internal step of the drive train (each communication step is split into equal steps no longer than this) for the thermal state and the energy integrals">
      <Real unit="s" min="1e-6" max="0.1" start="0.001"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="trolley.ratedTorque" valueReference="10" causality="parameter" variability="fixed" description="Rated (continuous) motor torque of the trolley (along the top beam: the crane's trolley.*; a wheel) drive">
      <Real unit="N.m" min="0.001" max="1000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="trolley.peakTorque" valueReference="11" causality="parameter" variability="fixed" description="Peak motor torque, available while the thermal state is below 1 (at least ratedTorque)">
      <Real unit="N.m" min="0.001" max="1000000.0" start="8.0"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="trolley.baseSpeed" valueReference="12" causality="parameter" variability="fixed" description="Motor base speed: constant torque below, constant power T_lim baseSpeed above">
      <Real unit="rad/s" min="0.01" max="100000.0" start="157.0"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="trolley.maxSpeed" valueReference="13" causality="parameter" variability="fixed" description="Motor maximum speed (at least baseSpeed): above it the motor gives no motoring torque, only braking torque">
      <Real unit="rad/s" min="0.01" max="100000.0" start="314.0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="trolley.rotorInertia" valueReference="14" causality="parameter" variability="fixed" description="Motor rotor inertia">
      <Real unit="kg.m2" min="0.0" max="10000.0" start="0.002"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="trolley.gearInertia" valueReference="15" causality="parameter" variability="fixed" description="Gearbox inertia at the motor side (with the brake disc and coupling)">
      <Real unit="kg.m2" min="0.0" max="10000.0" start="0.0005"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="trolley.gearRatio" valueReference="16" causality="parameter" variability="fixed" description="Gear ratio: motor turns per wheel turn">
      <Real min="0.001" max="100000.0" start="7.5"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="trolley.efficiencyMotoring" valueReference="17" causality="parameter" variability="fixed" description="Drive efficiency when motoring (motor power to the axis): P_axis = efficiencyMotoring P_motor">
      <Real min="0.01" max="1.0" start="0.9"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="trolley.efficiencyRegenerating" valueReference="18" causality="parameter" variability="fixed" description="Drive efficiency when regenerating (axis power back to the motor): P_motor = efficiencyRegenerating P_axis">
      <Real min="0.01" max="1.0" start="0.88"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="trolley.radius" valueReference="19" causality="parameter" variability="fixed" description="Radius of the wheel">
      <Real unit="m" min="0.001" max="100.0" start="0.1"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="trolley.thermalTimeConstant" valueReference="20" causality="parameter" variability="fixed" description="Time constant tau of the I2t thermal proxy: tau dtheta/dt = (T / ratedTorque)^2 - theta">
      <Real unit="s" min="0.1" max="1000000.0" start="600.0"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="trolley.brakeForce" valueReference="21" causality="parameter" variability="fixed" description="Force capacity of the holding brake at the axis">
      <Real unit="N" min="0.0" max="1000000000.0" start="600.0"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="trolley.reflectedMass" valueReference="22" causality="calculatedParameter" variability="fixed" description="Rotor and gear inertia reflected to the axis, (rotorInertia + gearInertia) gearRatio^2 / radius^2: the crane carries it in its mass matrix">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="trolley.ratedForce" valueReference="23" causality="calculatedParameter" variability="fixed" description="Force at the axis at rated torque, ratedTorque gearRatio / radius (no losses)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="trolley.torqueDemand" valueReference="24" causality="input" variability="continuous" description="Motor torque the controller asks for (positive drives the axis towards +speed)">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="trolley.speed" valueReference="25" causality="input" variability="continuous" description="Axis speed (connect the crane's trolley.v)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="trolley.brake" valueReference="26" causality="input" variability="continuous" description="Holding brake command: 0 released, 1 engaged (the brake holds up to brake x brakeForce; values between apply it partly); while above 0 the motor gives no torque">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="trolley.force" valueReference="27" causality="output" variability="continuous" description="Force of the drive on the crane along the axis (for the hoist: the rope force, positive pulling the payload up)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="trolley.motorSpeed" valueReference="28" causality="output" variability="continuous" description="Motor speed, speed gearRatio / radius">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="trolley.motorTorque" valueReference="29" causality="output" variability="continuous" description="Motor torque: torqueDemand within +-torqueLimit (0 while the brake is applied)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="trolley.torqueLimit" valueReference="30" causality="output" variability="continuous" description="Torque limit for the demand's direction at this motor speed: peak or rated (thermal state) times min(1, baseSpeed / |motorSpeed|); 0 for motoring above maxSpeed">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="trolley.electricalPower" valueReference="31" causality="output" variability="continuous" description="Electrical power, motorTorque motorSpeed (positive motoring, negative regenerating)">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="trolley.mechanicalPower" valueReference="32" causality="output" variability="continuous" description="Mechanical power delivered to the axis, force speed">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="trolley.energyDrawn" valueReference="33" causality="output" variability="continuous" description="Electrical energy drawn, the integral of the positive part of electricalPower">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="trolley.energyRegenerated" valueReference="34" causality="output" variability="continuous" description="Electrical energy regenerated, the integral of the negative part of electricalPower">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="trolley.work" valueReference="35" causality="output" variability="continuous" description="Mechanical work done on the axis, the integral of mechanicalPower">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="trolley.thermalState" valueReference="36" causality="output" variability="continuous" description="I2t thermal state theta (1 = the motor's continuous limit)">
      <Real/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="trolley.torqueLimited" valueReference="37" causality="output" variability="discrete" description="The demand exceeds the torque limit (the torque is clamped)">
      <Boolean/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="gantry.ratedTorque" valueReference="50" causality="parameter" variability="fixed" description="Rated (continuous) motor torque of the gantry (along the rails: the crane's gantry.*; the wheels lumped as one) drive">
      <Real unit="N.m" min="0.001" max="1000000.0" start="8.0"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="gantry.peakTorque" valueReference="51" causality="parameter" variability="fixed" description="Peak motor torque, available while the thermal state is below 1 (at least ratedTorque)">
      <Real unit="N.m" min="0.001" max="1000000.0" start="16.0"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="gantry.baseSpeed" valueReference="52" causality="parameter" variability="fixed" description="Motor base speed: constant torque below, constant power T_lim baseSpeed above">
      <Real unit="rad/s" min="0.01" max="100000.0" start="157.0"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="gantry.maxSpeed" valueReference="53" causality="parameter" variability="fixed" description="Motor maximum speed (at least baseSpeed): above it the motor gives no motoring torque, only braking torque">
      <Real unit="rad/s" min="0.01" max="100000.0" start="314.0"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="gantry.rotorInertia" valueReference="54" causality="parameter" variability="fixed" description="Motor rotor inertia">
      <Real unit="kg.m2" min="0.0" max="10000.0" start="0.005"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="gantry.gearInertia" valueReference="55" causality="parameter" variability="fixed" description="Gearbox inertia at the motor side (with the brake disc and coupling)">
      <Real unit="kg.m2" min="0.0" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="gantry.gearRatio" valueReference="56" causality="parameter" variability="fixed" description="Gear ratio: motor turns per wheel turn">
      <Real min="0.001" max="100000.0" start="25.0"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="gantry.efficiencyMotoring" valueReference="57" causality="parameter" variability="fixed" description="Drive efficiency when motoring (motor power to the axis): P_axis = efficiencyMotoring P_motor">
      <Real min="0.01" max="1.0" start="0.9"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="gantry.efficiencyRegenerating" valueReference="58" causality="parameter" variability="fixed" description="Drive efficiency when regenerating (axis power back to the motor): P_motor = efficiencyRegenerating P_axis">
      <Real min="0.01" max="1.0" start="0.88"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="gantry.radius" valueReference="59" causality="parameter" variability="fixed" description="Radius of the wheel">
      <Real unit="m" min="0.001" max="100.0" start="0.2"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="gantry.thermalTimeConstant" valueReference="60" causality="parameter" variability="fixed" description="Time constant tau of the I2t thermal proxy: tau dtheta/dt = (T / ratedTorque)^2 - theta">
      <Real unit="s" min="0.1" max="1000000.0" start="900.0"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="gantry.brakeForce" valueReference="61" causality="parameter" variability="fixed" description="Force capacity of the holding brake at the axis">
      <Real unit="N" min="0.0" max="1000000000.0" start="3000.0"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="gantry.reflectedMass" valueReference="62" causality="calculatedParameter" variability="fixed" description="Rotor and gear inertia reflected to the axis, (rotorInertia + gearInertia) gearRatio^2 / radius^2: the crane carries it in its mass matrix">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="gantry.ratedForce" valueReference="63" causality="calculatedParameter" variability="fixed" description="Force at the axis at rated torque, ratedTorque gearRatio / radius (no losses)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="gantry.torqueDemand" valueReference="64" causality="input" variability="continuous" description="Motor torque the controller asks for (positive drives the axis towards +speed)">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="gantry.speed" valueReference="65" causality="input" variability="continuous" description="Axis speed (connect the crane's gantry.v)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="gantry.brake" valueReference="66" causality="input" variability="continuous" description="Holding brake command: 0 released, 1 engaged (the brake holds up to brake x brakeForce; values between apply it partly); while above 0 the motor gives no torque">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="gantry.force" valueReference="67" causality="output" variability="continuous" description="Force of the drive on the crane along the axis (for the hoist: the rope force, positive pulling the payload up)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="gantry.motorSpeed" valueReference="68" causality="output" variability="continuous" description="Motor speed, speed gearRatio / radius">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="gantry.motorTorque" valueReference="69" causality="output" variability="continuous" description="Motor torque: torqueDemand within +-torqueLimit (0 while the brake is applied)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="gantry.torqueLimit" valueReference="70" causality="output" variability="continuous" description="Torque limit for the demand's direction at this motor speed: peak or rated (thermal state) times min(1, baseSpeed / |motorSpeed|); 0 for motoring above maxSpeed">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="gantry.electricalPower" valueReference="71" causality="output" variability="continuous" description="Electrical power, motorTorque motorSpeed (positive motoring, negative regenerating)">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="gantry.mechanicalPower" valueReference="72" causality="output" variability="continuous" description="Mechanical power delivered to the axis, force speed">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="gantry.energyDrawn" valueReference="73" causality="output" variability="continuous" description="Electrical energy drawn, the integral of the positive part of electricalPower">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="gantry.energyRegenerated" valueReference="74" causality="output" variability="continuous" description="Electrical energy regenerated, the integral of the negative part of electricalPower">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="gantry.work" valueReference="75" causality="output" variability="continuous" description="Mechanical work done on the axis, the integral of mechanicalPower">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="gantry.thermalState" valueReference="76" causality="output" variability="continuous" description="I2t thermal state theta (1 = the motor's continuous limit)">
      <Real/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="gantry.torqueLimited" valueReference="77" causality="output" variability="discrete" description="The demand exceeds the torque limit (the torque is clamped)">
      <Boolean/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="hoist.ratedTorque" valueReference="90" causality="parameter" variability="fixed" description="Rated (continuous) motor torque of the hoist (the rope on the drum; positive hoisting up) drive">
      <Real unit="N.m" min="0.001" max="1000000.0" start="18.0"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="hoist.peakTorque" valueReference="91" causality="parameter" variability="fixed" description="Peak motor torque, available while the thermal state is below 1 (at least ratedTorque)">
      <Real unit="N.m" min="0.001" max="1000000.0" start="36.0"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="hoist.baseSpeed" valueReference="92" causality="parameter" variability="fixed" description="Motor base speed: constant torque below, constant power T_lim baseSpeed above">
      <Real unit="rad/s" min="0.01" max="100000.0" start="157.0"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="hoist.maxSpeed" valueReference="93" causality="parameter" variability="fixed" description="Motor maximum speed (at least baseSpeed): above it the motor gives no motoring torque, only braking torque">
      <Real unit="rad/s" min="0.01" max="100000.0" start="314.0"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="hoist.rotorInertia" valueReference="94" causality="parameter" variability="fixed" description="Motor rotor inertia">
      <Real unit="kg.m2" min="0.0" max="10000.0" start="0.004"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="hoist.gearInertia" valueReference="95" causality="parameter" variability="fixed" description="Gearbox inertia at the motor side (with the brake disc and coupling)">
      <Real unit="kg.m2" min="0.0" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- 64 --><ScalarVariable name="hoist.gearRatio" valueReference="96" causality="parameter" variability="fixed" description="Gear ratio: motor turns per drum turn">
      <Real min="0.001" max="100000.0" start="45.0"/>
    </ScalarVariable>
    <!-- 65 --><ScalarVariable name="hoist.efficiencyMotoring" valueReference="97" causality="parameter" variability="fixed" description="Drive efficiency when motoring (motor power to the axis): P_axis = efficiencyMotoring P_motor">
      <Real min="0.01" max="1.0" start="0.88"/>
    </ScalarVariable>
    <!-- 66 --><ScalarVariable name="hoist.efficiencyRegenerating" valueReference="98" causality="parameter" variability="fixed" description="Drive efficiency when regenerating (axis power back to the motor): P_motor = efficiencyRegenerating P_axis">
      <Real min="0.01" max="1.0" start="0.85"/>
    </ScalarVariable>
    <!-- 67 --><ScalarVariable name="hoist.radius" valueReference="99" causality="parameter" variability="fixed" description="Radius of the drum">
      <Real unit="m" min="0.001" max="100.0" start="0.15"/>
    </ScalarVariable>
    <!-- 68 --><ScalarVariable name="hoist.thermalTimeConstant" valueReference="100" causality="parameter" variability="fixed" description="Time constant tau of the I2t thermal proxy: tau dtheta/dt = (T / ratedTorque)^2 - theta">
      <Real unit="s" min="0.1" max="1000000.0" start="900.0"/>
    </ScalarVariable>
    <!-- 69 --><ScalarVariable name="hoist.brakeForce" valueReference="101" causality="parameter" variability="fixed" description="Force capacity of the holding brake at the axis">
      <Real unit="N" min="0.0" max="1000000000.0" start="8000.0"/>
    </ScalarVariable>
    <!-- 70 --><ScalarVariable name="hoist.reflectedMass" valueReference="102" causality="calculatedParameter" variability="fixed" description="Rotor and gear inertia reflected to the axis, (rotorInertia + gearInertia) gearRatio^2 / radius^2: the crane carries it in its mass matrix">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 71 --><ScalarVariable name="hoist.ratedForce" valueReference="103" causality="calculatedParameter" variability="fixed" description="Force at the axis at rated torque, ratedTorque gearRatio / radius (no losses)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 72 --><ScalarVariable name="hoist.torqueDemand" valueReference="104" causality="input" variability="continuous" description="Motor torque the controller asks for (positive drives the axis towards +speed)">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 73 --><ScalarVariable name="hoist.speed" valueReference="105" causality="input" variability="continuous" description="Rope speed, positive hoisting up (the negative of the crane's hoist.rate, which is positive lowering)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 74 --><ScalarVariable name="hoist.brake" valueReference="106" causality="input" variability="continuous" description="Holding brake command: 0 released, 1 engaged (the brake holds up to brake x brakeForce; values between apply it partly); while above 0 the motor gives no torque">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- 75 --><ScalarVariable name="hoist.force" valueReference="107" causality="output" variability="continuous" description="Force of the drive on the crane along the axis (for the hoist: the rope force, positive pulling the payload up)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 76 --><ScalarVariable name="hoist.motorSpeed" valueReference="108" causality="output" variability="continuous" description="Motor speed, speed gearRatio / radius">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 77 --><ScalarVariable name="hoist.motorTorque" valueReference="109" causality="output" variability="continuous" description="Motor torque: torqueDemand within +-torqueLimit (0 while the brake is applied)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 78 --><ScalarVariable name="hoist.torqueLimit" valueReference="110" causality="output" variability="continuous" description="Torque limit for the demand's direction at this motor speed: peak or rated (thermal state) times min(1, baseSpeed / |motorSpeed|); 0 for motoring above maxSpeed">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 79 --><ScalarVariable name="hoist.electricalPower" valueReference="111" causality="output" variability="continuous" description="Electrical power, motorTorque motorSpeed (positive motoring, negative regenerating)">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 80 --><ScalarVariable name="hoist.mechanicalPower" valueReference="112" causality="output" variability="continuous" description="Mechanical power delivered to the axis, force speed">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 81 --><ScalarVariable name="hoist.energyDrawn" valueReference="113" causality="output" variability="continuous" description="Electrical energy drawn, the integral of the positive part of electricalPower">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 82 --><ScalarVariable name="hoist.energyRegenerated" valueReference="114" causality="output" variability="continuous" description="Electrical energy regenerated, the integral of the negative part of electricalPower">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 83 --><ScalarVariable name="hoist.work" valueReference="115" causality="output" variability="continuous" description="Mechanical work done on the axis, the integral of mechanicalPower">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 84 --><ScalarVariable name="hoist.thermalState" valueReference="116" causality="output" variability="continuous" description="I2t thermal state theta (1 = the motor's continuous limit)">
      <Real/>
    </ScalarVariable>
    <!-- 85 --><ScalarVariable name="hoist.torqueLimited" valueReference="117" causality="output" variability="discrete" description="The demand exceeds the torque limit (the torque is clamped)">
      <Boolean/>
    </ScalarVariable>
    <!-- 86 --><ScalarVariable name="energy.drawn" valueReference="200" causality="output" variability="continuous" description="Electrical energy drawn by the three drives">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 87 --><ScalarVariable name="energy.regenerated" valueReference="201" causality="output" variability="continuous" description="Electrical energy regenerated by the three drives">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 88 --><ScalarVariable name="emergencyStop" valueReference="300" causality="input" variability="discrete" description="Emergency stop: while true every axis's holding brake is engaged at full capacity (as brake = 1) and its motor gives no torque, whatever the brake inputs">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="75"/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="75"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
