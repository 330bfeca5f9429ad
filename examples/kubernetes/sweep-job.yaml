# A grid as a Kubernetes Indexed Job (docs/design.md §4.4): pod i runs shard i+1 of N, reading
# JOB_COMPLETION_INDEX (0-based) through `--shard auto`; N is the Job's completions, passed as
# --shard-count because a pod's environment does not hold it (keep the two equal). Each shard
# writes its run directory on the shared volume; merge-job.yaml then combines them.
#   kubectl apply -f sweep-job.yaml && kubectl wait --for=condition=complete job/arcverify-sweep
#   kubectl apply -f merge-job.yaml
# The image is yours: any with arcverify on its PATH (the .deb, or a build).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: arcverify-runs
spec:
  accessModes: [ReadWriteMany]
  resources:
    requests:
      storage: 1Gi
---
apiVersion: v1
kind: ConfigMap
metadata:
  name: arcverify-grid
data:
  grid.toml: |
    [grid]
    n = { range = [3, 5] }
    kappa = { logspace = [0.1, 1e4, 4] }
    tf = [5.0]
    c = [1.0]

    [run]
    methods = ["closed_form", "certified"]
---
apiVersion: batch/v1
kind: Job
metadata:
  name: arcverify-sweep
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 4
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: sweep
          image: arcverify:latest
          command:
            - sh
            - -c
            - >-
              exec arcverify sweep -q --grid /grid/grid.toml --shard auto --shard-count 4
              --jobs 1 --out /runs/shard-$JOB_COMPLETION_INDEX
          volumeMounts:
            - {name: runs, mountPath: /runs}
            - {name: grid, mountPath: /grid}
      volumes:
        - name: runs
          persistentVolumeClaim: {claimName: arcverify-runs}
        - name: grid
          configMap: {name: arcverify-grid}
