# pathcast batch on Kubernetes as an Indexed Job (README "Render farms").
#
#   kubectl apply -f farm/k8s/pvc.yaml            # once; copy scenes, paths, jobs.yaml into it
#   kubectl apply -f farm/k8s/indexed-job.yaml
#   kubectl wait --for=condition=complete job/pathcast-render --timeout=24h
#   kubectl apply -f farm/k8s/encode-job.yaml
#
# Each pod is one shard: Kubernetes sets JOB_COMPLETION_INDEX (0 … completions-1)
# and pathcast reads it with PATHCAST_SHARDS as `--shard I/N` (docs/cli.md#shards), so
# PATHCAST_SHARDS must equal `completions`. A pod that is preempted, evicted or
# retried re-runs the same index, hence the same frames: complete frames are
# skipped (resume is the default) and stale temporaries removed.
apiVersion: batch/v1
kind: Job
metadata:
  name: pathcast-render
  labels: {app.kubernetes.io/name: pathcast, app.kubernetes.io/component: render}
spec:
  completionMode: Indexed
  completions: 8                # the number of shards: keep PATHCAST_SHARDS equal
  parallelism: 8                # how many run at once (at most completions)
  # Each index retried on its own (Kubernetes ≥ 1.29; drop on older clusters
  # and use backoffLimit instead): one bad node does not fail the others.
  backoffLimitPerIndex: 3
  podFailurePolicy:
    rules:
      # Preemption, eviction, node drain: retry without using up the index's
      # retries; the rerun resumes where the killed pod stopped.
      - action: Ignore
        onPodConditions:
          - type: DisruptionTarget
      # 64 usage, 65 bad input data, 66 missing input file (docs/cli.md#exit-statuses): every
      # retry would fail the same way, so stop the whole Job at once.
      - action: FailJob
        onExitCodes:
          containerName: pathcast
          operator: In
          values: [64, 65, 66]
  template:
    metadata:
      labels: {app.kubernetes.io/name: pathcast, app.kubernetes.io/component: render}
    spec:
      restartPolicy: Never      # required by podFailurePolicy
      # pathcast stops on SIGTERM after removing its temporaries (exit 143).
      terminationGracePeriodSeconds: 60
      containers:
        - name: pathcast
          image: pathcast:latest          # an image with pathcast on PATH (README "Render farms")
          command: [pathcast, batch, /data/jobs.yaml, --threads, "2"]
          env:
            - name: PATHCAST_SHARDS
              value: "8"                  # = completions
          resources:
            requests: {cpu: "2", memory: 2Gi}
            limits: {cpu: "2", memory: 4Gi}
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: pathcast-data
