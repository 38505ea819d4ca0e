# render: Embree scene built once, pinhole camera, integrators, film, tiled frame loop.
pathcast_module(pathcast_render DEPS pathcast_base pathcast_path pathcast_scene embree TBB::tbb)
