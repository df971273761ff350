"""The world: robot (URDF + pytorch-kinematics), scenes, pybullet, symbolic domain, pictures."""
