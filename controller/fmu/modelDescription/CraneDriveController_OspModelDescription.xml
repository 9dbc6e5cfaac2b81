<?xml version="1.0" encoding="utf-8"?>
<!-- OSP interface description of CraneDriveController.fmu: the measurements it reads (in
     GantryCrane's order, so that one variable-group connection wires them) and the drive
     forces and acceleration commands it gives. Beside the FMU as
     CraneDriveController_OspModelDescription.xml. -->
<OspModelDescription xmlns="https://open-simulation-platform.com/OspModelDescription/1.0.0" version="1.0">
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" A="0" K="0" mol="0" cd="0" rad="0" factor="1.0" offset="0.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit kg="0" m="1" s="-1" A="0" K="0" mol="0" cd="0" rad="0" factor="1.0" offset="0.0"/>
    </Unit>
    <Unit name="m">
      <BaseUnit kg="0" m="1" s="0" A="0" K="0" mol="0" cd="0" rad="0" factor="1.0" offset="0.0"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit kg="0" m="1" s="-2" A="0" K="0" mol="0" cd="0" rad="0" factor="1.0" offset="0.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit kg="0" m="0" s="0" A="0" K="0" mol="0" cd="0" rad="1" factor="1.0" offset="0.0"/>
    </Unit>
  </UnitDefinitions>
  <VariableGroups>
    <!-- what it measures on the crane -->
    <Generic name="measurements">
      <Variable ref="trolley.sMeasured" unit="m"/>
      <Variable ref="trolley.vMeasured" unit="m/s"/>
      <Variable ref="gantry.sMeasured" unit="m"/>
      <Variable ref="gantry.vMeasured" unit="m/s"/>
      <Variable ref="hoist.length" unit="m"/>
      <Variable ref="hoist.vMeasured" unit="m/s"/>
      <Variable ref="hoist.aMeasured" unit="m/s2"/>
      <Variable ref="cable.tension" unit="N"/>
      <Variable ref="payload.thetaX" unit="rad"/>
      <Variable ref="payload.thetaY" unit="rad"/>
    </Generic>
    <!-- the lagged, limited drive forces (hoist: the rope's pull) -->
    <Generic name="driveForces">
      <Variable ref="trolley.driveForce" unit="N"/>
      <Variable ref="gantry.driveForce" unit="N"/>
      <Variable ref="hoist.driveForce" unit="N"/>
    </Generic>
    <!-- for the crane's acceleration modes -->
    <Generic name="accelerationCommands">
      <Variable ref="trolley.accelerationCmd" unit="m/s2"/>
      <Variable ref="gantry.accelerationCmd" unit="m/s2"/>
      <Variable ref="hoist.accelerationCmd" unit="m/s2"/>
    </Generic>
  </VariableGroups>
</OspModelDescription>
