# Coating time and quality from the device-scale collisions (thesis sec. 4.4.1-4.4.2).
maic_physics_plugin(coating ENGINE_LINK maic::contact)
