# Co-active updates aggregated over batches of feedback (the paper's batch mode).
mode: batch
batch_size: 10
lr_lang: 1.0
lr_plan: 1.0
update_lang: true
update_plan: true
boolean_weight: 0.3
average: true
