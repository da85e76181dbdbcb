,ass
ma†††††††††
