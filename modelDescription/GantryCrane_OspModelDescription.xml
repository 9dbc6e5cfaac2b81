<?xml version="1.0" encoding="utf-8"?>
<!-- OSP interface description of GantryCrane.fmu (OSP Interface Specification 1.0): one
     linear mechanical port per axis, force in and speed out, whose product is the power the
     drive delivers (trolley.power, gantry.power, hoist.power) in the force modes
     (trolley.mode = 4, gantry.mode = 4, hoist.mode = 2); and the measurements a drive
     controller reads. libcosim finds it beside the FMU as GantryCrane_OspModelDescription.xml
     (packaging writes it there); tests/osp_descriptions.rs checks every reference. -->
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
    <!-- the trolley along +X of the beam -->
    <LinearMechanicalPort name="trolley.port">
      <Force name="trolley.port.force">
        <Variable ref="trolley.forceIn" unit="N"/>
      </Force>
      <LinearVelocity name="trolley.port.velocity">
        <Variable ref="trolley.v" unit="m/s"/>
      </LinearVelocity>
    </LinearMechanicalPort>
    <!-- the gantry along +Y of the rails -->
    <LinearMechanicalPort name="gantry.port">
      <Force name="gantry.port.force">
        <Variable ref="gantry.forceIn" unit="N"/>
      </Force>
      <LinearVelocity name="gantry.port.velocity">
        <Variable ref="gantry.v" unit="m/s"/>
      </LinearVelocity>
    </LinearMechanicalPort>
    <!-- the rope: pull holding the payload up, speed positive hoisting up -->
    <LinearMechanicalPort name="hoist.port">
      <Force name="hoist.port.force">
        <Variable ref="hoist.forceIn" unit="N"/>
      </Force>
      <LinearVelocity name="hoist.port.velocity">
        <Variable ref="hoist.liftSpeed" unit="m/s"/>
      </LinearVelocity>
    </LinearMechanicalPort>
    <!-- what a drive controller measures, in CraneDriveController's order -->
    <Generic name="measurements">
      <Variable ref="trolley.s" unit="m"/>
      <Variable ref="trolley.v" unit="m/s"/>
      <Variable ref="gantry.y" unit="m"/>
      <Variable ref="gantry.v" unit="m/s"/>
      <Variable ref="hoist.length" unit="m"/>
      <Variable ref="hoist.rate" unit="m/s"/>
      <Variable ref="hoist.acceleration" unit="m/s2"/>
      <Variable ref="cable.tension" unit="N"/>
      <Variable ref="payload.thetaX" unit="rad"/>
      <Variable ref="payload.thetaY" unit="rad"/>
    </Generic>
  </VariableGroups>
</OspModelDescription>
