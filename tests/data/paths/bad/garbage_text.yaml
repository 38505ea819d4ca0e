}{ ]][ :: camera-path
