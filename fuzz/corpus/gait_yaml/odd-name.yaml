name: "cafÃ©\nÿ,\x00"
groups: [[FL, HR], [FR, HL]]
limiter: while-returning
