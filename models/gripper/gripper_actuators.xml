<!-- The gripper's defaults, coupling and drive: include at the top level of a
     scene that mounts models/gripper/gripper_body.xml.
     The drive is a position servo on the left finger (ctrl 0 = open, 0.0425 m
     = closed; a closing command aims 0.03 m past closed, so that the force
     limit, not the gain, sets the squeeze) with a stiff gain and a force
     limit of twice the grip force (it moves both fingers: each squeezes with
     half of it; 2F-85: 20-235 N; default 100 N, binpick changes it per run) and a
     velocity term of 50 N s/m (with the two finger joints' 40 each, about 1.2 times
     critical damping on the fingers' 0.14 kg). MuJoCo 2.2.2's Euler takes an
     actuator's velocity term explicitly: at the 2 ms step it is stable below about
     150 N s/m (200, the earlier value, made the open fingers buzz at 0.5 m/s with the
     force flipping between its limits every step; README, the choices table). Moving
     the damping into the joints instead (which Euler integrates implicitly, but after
     the constraint solver) dropped the hold test's cylinder. The right finger
     follows through a joint equality, so the fingers close symmetrically. Pads: friction 1.0
     with priority over the objects, condim 4 (torsional friction 0.005 m: it resists
     the spin of a held object; at 0.01 m MuJoCo 2.2.2 diverged on a light object held
     at the full squeeze, README, the choices table), stiff solref/solimp so that the
     pads do not sink. The gripper's other geoms (coupling, palm, finger links) take
     the same stiff solref/solimp, with solmix="1000" so that theirs, not the object's
     default, sets a contact's stiffness (friction stays the larger of the two):
     MuJoCo's contact softness scales with the bodies' effective mass, and at the
     default 0.02 s a link closing on a light object under the drive's force sank
     into it and carried it impaled through the release (README, the choices table,
     "The gripper's links"). -->
<mujoco>
  <default>
    <default class="gripper">
      <joint armature="0.01" damping="40" limited="true"/>
      <geom contype="1" conaffinity="1" group="2" mass="0.05" friction="0.8 0.005 0.0001"
            solref="0.004 1" solimp="0.95 0.99 0.001" solmix="1000"/>
      <default class="pad">
        <geom type="capsule" size="0.004" friction="1.0 0.005 0.0001" priority="1" condim="4"
              solref="0.004 1" solimp="0.95 0.99 0.001" rgba="0.1 0.1 0.1 1" mass="0.005"/>
      </default>
    </default>
  </default>
  <equality>
    <joint name="finger_coupling" joint1="finger_right" joint2="finger_left" polycoef="0 1 0 0 0"
           solref="0.002 1"/>
  </equality>
  <contact>
    <exclude body1="finger_left" body2="gripper"/>
    <exclude body1="finger_right" body2="gripper"/>
    <exclude body1="gripper" body2="wrist_3_link"/>
  </contact>
  <actuator>
    <general name="gripper" joint="finger_left" ctrllimited="true" ctrlrange="0 0.0725" forcelimited="true"
             forcerange="-200 200" gaintype="fixed" biastype="affine" gainprm="20000" biasprm="0 -20000 -50"/>
  </actuator>
</mujoco>
