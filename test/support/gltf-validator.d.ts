/** The part of the Khronos glTF validator's npm package that the tests use. */
declare module 'gltf-validator' {
  interface Message {
    code: string;
    message: string;
    severity: number;
    pointer?: string;
  }
  interface Report {
    issues: { numErrors: number; numWarnings: number; numInfos: number; messages: Message[] };
  }
  export function validateBytes(data: Uint8Array, options?: { maxIssues?: number; uri?: string }): Promise<Report>;
  const validator: { validateBytes: typeof validateBytes };
  export default validator;
}
