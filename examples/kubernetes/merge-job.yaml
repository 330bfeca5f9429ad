# The follow-up of sweep-job.yaml: once every index has completed, one pod merges the shards on
# the shared volume into /runs/all (merge refuses a missing or repeated shard) and reports it.
apiVersion: batch/v1
kind: Job
metadata:
  name: arcverify-merge
spec:
  completions: 1
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: arcverify:latest
          command:
            - sh
            - -c
            - exec arcverify merge /runs/shard-* --out /runs/all && arcverify report /runs/all
          volumeMounts:
            - {name: runs, mountPath: /runs}
      volumes:
        - name: runs
          persistentVolumeClaim: {claimName: arcverify-runs}
