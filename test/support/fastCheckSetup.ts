import fc from 'fast-check';

// In CI every property test runs from a fixed seed, so a submission's result does not depend on chance; on a
// developer's machine each run explores new cases (fast-check prints the seed of a failure to replay it).
if (process.env.CI) fc.configureGlobal({ seed: 20061214 });
