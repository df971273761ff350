"""Where a segment ends: an action's goal options (:mod:`.resolve`).

Also the scene's IK reach table (:mod:`.reach`) and the batched IK it is built with (:mod:`.ik`).
"""
