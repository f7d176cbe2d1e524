// One benchmark case: setup() builds the scene and returns the function that performs one
// frame's work (1/90 s of simulated time); the runner times `frames` calls of it.
export interface BenchCase {
  name: string;
  frames: number;
  setup(): () => void;
}
