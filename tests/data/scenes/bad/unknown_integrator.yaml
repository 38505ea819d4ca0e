scene: 1
render: {integrator: normal}
