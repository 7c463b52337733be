"""Simulator side of letgo: the MuJoCo hand with BioTACs, the objects, stored grasps."""
