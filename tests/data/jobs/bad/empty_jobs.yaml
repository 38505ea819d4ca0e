# nothing to do
batch: 1
jobs: []
