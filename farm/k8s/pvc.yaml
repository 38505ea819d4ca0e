# The shared volume of a pathcast render on Kubernetes (README "Render
# farms"): scenes, paths, the jobs file and every output live on it, so all
# pods of the Indexed Job and the encode Job see the same files.
# ReadWriteMany: many pods on many nodes write frames into it at once (NFS,
# CephFS, EFS, Filestore, Azure Files, …). Frames are written atomically
# (temporary file + rename in the same directory, docs/outputs.md#atomic-writes), which such
# file systems support.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: pathcast-data
spec:
  accessModes: [ReadWriteMany]
  # storageClassName: nfs-client   # a class of your cluster that offers RWX
  resources:
    requests:
      storage: 50Gi
