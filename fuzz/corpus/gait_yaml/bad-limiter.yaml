name: odd
groups: [[FL], [FR], [HL], [HR]]
limiter: sometimes
