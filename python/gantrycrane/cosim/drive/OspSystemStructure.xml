<?xml version="1.0" encoding="utf-8"?>
<!-- The crane drive system: GantryCrane.fmu (trolley, gantry and hoist in input mode) in the
     loop with CraneDriveController.fmu (profile, input shaper, PI speed control, drive lag and
     force limit per axis). A 12 m trolley move from s = 1 m to 13 m on a 14 m beam (so the
     trolley never reaches an end stop), 400 kg payload on a 5 m cable, the gantry holding
     position, the hoist drive holding the cable length (drives.hoist.distance = 0; set it,
     e.g. to 2 with hoist.vmax = hoist.amax = 0.2, for the combined trolley and lowering move
     of docs/drive-system.md).
     Run it with libcosim (cosim run python/gantrycrane/cosim/drive, or libcosimpy's from_osp_config_file) or
     with python -m gantrycrane.cosim.drive.run_fmpy, which reads this file. Sources are relative to this
     directory: build the FMUs first (scripts/drive-system does). -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.01</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="crane" source="../../../../target/fmu/GantryCrane.fmu">
      <InitialValues>
        <InitialValue variable="frame.L"><Real value="14"/></InitialValue>
        <InitialValue variable="trolley.mode"><Integer value="3"/></InitialValue>
        <InitialValue variable="trolley.s0"><Real value="1"/></InitialValue>
        <InitialValue variable="trolley.mass"><Real value="200"/></InitialValue>
        <InitialValue variable="gantry.mode"><Integer value="3"/></InitialValue>
        <InitialValue variable="hoist.mode"><Integer value="1"/></InitialValue>
        <InitialValue variable="hoist.length0"><Real value="5"/></InitialValue>
        <InitialValue variable="payload.mass"><Real value="400"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="drives" source="../../../../target/fmu/CraneDriveController.fmu">
      <InitialValues>
        <InitialValue variable="shaper.type"><Integer value="1"/></InitialValue>
        <InitialValue variable="shaper.tracking"><Integer value="1"/></InitialValue>
        <InitialValue variable="trolley.distance"><Real value="12"/></InitialValue>
        <InitialValue variable="trolley.vmax"><Real value="1"/></InitialValue>
        <InitialValue variable="trolley.amax"><Real value="0.5"/></InitialValue>
        <InitialValue variable="trolley.tStart"><Real value="1"/></InitialValue>
        <InitialValue variable="trolley.mass"><Real value="200"/></InitialValue>
        <InitialValue variable="trolley.forceMax"><Real value="2000"/></InitialValue>
        <InitialValue variable="gantry.distance"><Real value="0"/></InitialValue>
        <InitialValue variable="gantry.mass"><Real value="1091"/></InitialValue>
        <InitialValue variable="hoist.distance"><Real value="0"/></InitialValue>
        <InitialValue variable="hoist.vmax"><Real value="0.2"/></InitialValue>
        <InitialValue variable="hoist.amax"><Real value="0.2"/></InitialValue>
        <InitialValue variable="hoist.tStart"><Real value="1"/></InitialValue>
        <InitialValue variable="hoist.mass"><Real value="400"/></InitialValue>
        <InitialValue variable="hoist.forceMax"><Real value="10000"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections>
    <!-- crane -> drives: what the drives measure -->
    <VariableConnection><Variable simulator="crane" name="trolley.s"/><Variable simulator="drives" name="trolley.sMeasured"/></VariableConnection>
    <VariableConnection><Variable simulator="crane" name="trolley.v"/><Variable simulator="drives" name="trolley.vMeasured"/></VariableConnection>
    <VariableConnection><Variable simulator="crane" name="gantry.y"/><Variable simulator="drives" name="gantry.sMeasured"/></VariableConnection>
    <VariableConnection><Variable simulator="crane" name="gantry.v"/><Variable simulator="drives" name="gantry.vMeasured"/></VariableConnection>
    <VariableConnection><Variable simulator="crane" name="hoist.length"/><Variable simulator="drives" name="hoist.length"/></VariableConnection>
    <VariableConnection><Variable simulator="crane" name="hoist.rate"/><Variable simulator="drives" name="hoist.vMeasured"/></VariableConnection>
    <VariableConnection><Variable simulator="crane" name="hoist.acceleration"/><Variable simulator="drives" name="hoist.aMeasured"/></VariableConnection>
    <VariableConnection><Variable simulator="crane" name="cable.tension"/><Variable simulator="drives" name="cable.tension"/></VariableConnection>
    <VariableConnection><Variable simulator="crane" name="payload.thetaX"/><Variable simulator="drives" name="payload.thetaX"/></VariableConnection>
    <VariableConnection><Variable simulator="crane" name="payload.thetaY"/><Variable simulator="drives" name="payload.thetaY"/></VariableConnection>
    <!-- drives -> crane: the acceleration commands -->
    <VariableConnection><Variable simulator="drives" name="trolley.accelerationCmd"/><Variable simulator="crane" name="trolley.accelerationIn"/></VariableConnection>
    <VariableConnection><Variable simulator="drives" name="gantry.accelerationCmd"/><Variable simulator="crane" name="gantry.accelerationIn"/></VariableConnection>
    <VariableConnection><Variable simulator="drives" name="hoist.accelerationCmd"/><Variable simulator="crane" name="hoist.accelerationIn"/></VariableConnection>
  </Connections>
</OspSystemStructure>
