# A stray ',' after the top-level map (a JSON habit). yaml-cpp's LoadAll
# never returned on this and filled memory with empty documents (fuzz_path_loader).
{camera-path: 1, keys: [{t: 0, position: [0, 0, 0], look_at: [0, 0, -1]}, {t: 1, position: [0, 0, 1], look_at: [0, 0, -1]}]},
