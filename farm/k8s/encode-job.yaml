# The encode step after farm/k8s/indexed-job.yaml (README "Render farms"):
# one pod that encodes each job's video from the finished frames. Apply it
# once `kubectl wait --for=condition=complete job/pathcast-render` returns.
apiVersion: batch/v1
kind: Job
metadata:
  name: pathcast-encode
  labels: {app.kubernetes.io/name: pathcast, app.kubernetes.io/component: encode}
spec:
  completions: 1
  backoffLimit: 2
  template:
    metadata:
      labels: {app.kubernetes.io/name: pathcast, app.kubernetes.io/component: encode}
    spec:
      restartPolicy: Never
      containers:
        - name: pathcast
          image: pathcast:latest
          command: [pathcast, batch, /data/jobs.yaml, --encode-only]
          resources:
            requests: {cpu: "2", memory: 1Gi}
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: pathcast-data
