<?xml version="1.0" encoding="utf-8"?>
<!-- The force-causal crane drive system (issue 15): CraneDriveController.fmu ("drives":
     profile, input shaper, PI speed loop, drive lag and force limit per axis) demands a force;
     a linear transformation per axis turns it into the motor torque r/N F that
     CraneDriveTrain.fmu ("train": motor envelope, gearbox efficiency, reflected inertia) takes;
     the drive train's force drives GantryCrane.fmu ("crane") with every axis force-driven
     (trolley.mode = 4, gantry.mode = 4, hoist.mode = 2) and its drives' reflected masses
     (train's *.reflectedMass) carried; the crane's speeds close the drive train's and the
     controller's loops. Crane and drive train are joined by their OSP ports (one
     VariableGroupConnection per axis: force one way, speed the other), crane and controller by
     the measurements group; libcosim finds the <modelName>_OspModelDescription.xml files beside
     the FMUs (packaging writes them to target/fmu). The example crane of docs/drive-system.md:
     a 14 m beam, 200 kg trolley from s = 1 m, 400 kg payload on 5 m of cable. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.01</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="crane" source="../../../../target/fmu/GantryCrane.fmu">
      <InitialValues>
        <InitialValue variable="frame.L"><Real value="14"/></InitialValue>
        <InitialValue variable="trolley.mode"><Integer value="4"/></InitialValue>
        <InitialValue variable="trolley.s0"><Real value="1"/></InitialValue>
        <InitialValue variable="trolley.mass"><Real value="200"/></InitialValue>
        <InitialValue variable="trolley.driveMass"><Real value="14.0625"/></InitialValue>
        <InitialValue variable="gantry.mode"><Integer value="4"/></InitialValue>
        <InitialValue variable="gantry.driveMass"><Real value="93.75"/></InitialValue>
        <InitialValue variable="hoist.mode"><Integer value="2"/></InitialValue>
        <InitialValue variable="hoist.driveMass"><Real value="450"/></InitialValue>
        <InitialValue variable="hoist.length0"><Real value="5"/></InitialValue>
        <InitialValue variable="payload.mass"><Real value="400"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="train" source="../../../../target/fmu/CraneDriveTrain.fmu"/>
    <Simulator name="drives" source="../../../../target/fmu/CraneDriveController.fmu">
      <InitialValues>
        <InitialValue variable="shaper.type"><Integer value="1"/></InitialValue>
        <InitialValue variable="shaper.tracking"><Integer value="1"/></InitialValue>
        <InitialValue variable="trolley.distance"><Real value="12"/></InitialValue>
        <InitialValue variable="trolley.vmax"><Real value="1"/></InitialValue>
        <InitialValue variable="trolley.amax"><Real value="0.5"/></InitialValue>
        <InitialValue variable="trolley.tStart"><Real value="1"/></InitialValue>
        <InitialValue variable="trolley.mass"><Real value="214"/></InitialValue>
        <InitialValue variable="trolley.forceMax"><Real value="600"/></InitialValue>
        <InitialValue variable="gantry.distance"><Real value="0"/></InitialValue>
        <InitialValue variable="gantry.mass"><Real value="1185"/></InitialValue>
        <InitialValue variable="gantry.forceMax"><Real value="2000"/></InitialValue>
        <InitialValue variable="hoist.distance"><Real value="0"/></InitialValue>
        <InitialValue variable="hoist.vmax"><Real value="0.2"/></InitialValue>
        <InitialValue variable="hoist.amax"><Real value="0.2"/></InitialValue>
        <InitialValue variable="hoist.tStart"><Real value="1"/></InitialValue>
        <InitialValue variable="hoist.mass"><Real value="850"/></InitialValue>
        <InitialValue variable="hoist.forceMax"><Real value="10000"/></InitialValue>
        <!-- no load filter: force-causal, the hoist loop is stable without it -->
        <InitialValue variable="hoist.tauLoad"><Real value="0"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Functions>
    <!-- force demand [N] -> motor torque [N m]: r / N of each axis (CraneDriveTrain's defaults) -->
    <LinearTransformation name="trolleyTorque" factor="0.013333333333333334" offset="0"/>
    <LinearTransformation name="gantryTorque" factor="0.008" offset="0"/>
    <LinearTransformation name="hoistTorque" factor="0.0033333333333333335" offset="0"/>
  </Functions>
  <Connections>
    <!-- crane <-> train: a power bond per axis (force to the crane, speed back) -->
    <VariableGroupConnection>
      <VariableGroup simulator="crane" name="trolley.port"/>
      <VariableGroup simulator="train" name="trolley.port"/>
    </VariableGroupConnection>
    <VariableGroupConnection>
      <VariableGroup simulator="crane" name="gantry.port"/>
      <VariableGroup simulator="train" name="gantry.port"/>
    </VariableGroupConnection>
    <VariableGroupConnection>
      <VariableGroup simulator="crane" name="hoist.port"/>
      <VariableGroup simulator="train" name="hoist.port"/>
    </VariableGroupConnection>
    <!-- crane -> drives: what the drives measure -->
    <VariableGroupConnection>
      <VariableGroup simulator="crane" name="measurements"/>
      <VariableGroup simulator="drives" name="measurements"/>
    </VariableGroupConnection>
    <!-- drives -> train: the force demands as motor torques -->
    <SignalConnection><Variable simulator="drives" name="trolley.driveForce"/><Signal function="trolleyTorque" name="in"/></SignalConnection>
    <SignalConnection><Signal function="trolleyTorque" name="out"/><Variable simulator="train" name="trolley.torqueDemand"/></SignalConnection>
    <SignalConnection><Variable simulator="drives" name="gantry.driveForce"/><Signal function="gantryTorque" name="in"/></SignalConnection>
    <SignalConnection><Signal function="gantryTorque" name="out"/><Variable simulator="train" name="gantry.torqueDemand"/></SignalConnection>
    <SignalConnection><Variable simulator="drives" name="hoist.driveForce"/><Signal function="hoistTorque" name="in"/></SignalConnection>
    <SignalConnection><Signal function="hoistTorque" name="out"/><Variable simulator="train" name="hoist.torqueDemand"/></SignalConnection>
  </Connections>
</OspSystemStructure>
