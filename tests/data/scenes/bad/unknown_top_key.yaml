scene: 1
objets: []
