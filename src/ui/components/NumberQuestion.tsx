import { useState } from 'react';
import { Dialog } from './Dialog.js';

/** A question whose answer is a number (Insert Time's frames); `answer` hears it, or null when dismissed. */
export interface Question {
  readonly title: string;
  readonly question: string;
  readonly initial: number;
  answer(value: number | null): void;
}

/** Asks for a number in a dialog: OK (or Enter) answers it, Cancel or Escape answers null. */
export function NumberQuestion({ question, onClose }: { question: Question; onClose: () => void }) {
  const [text, setText] = useState(String(question.initial));
  const value = Number(text);
  const valid = text.trim() !== '' && Number.isFinite(value);
  return (
    <Dialog
      title={question.title}
      onClose={() => {
        // After OK has answered, this null is ignored: a question is answered once.
        question.answer(null);
        onClose();
      }}
    >
      <form
        method="dialog"
        onSubmit={(e) => {
          const cancelled = (e.nativeEvent as SubmitEvent).submitter?.getAttribute('value') === 'cancel';
          if (!cancelled && valid) question.answer(value);
        }}
      >
        <label className="question">
          {question.question}
          <input type="number" step="any" value={text} autoFocus aria-label={question.question} onChange={(e) => setText(e.target.value)} />
        </label>
        <div className="buttons">
          <button type="submit" value="cancel" formNoValidate>
            Cancel
          </button>
          <button type="submit" disabled={!valid}>
            OK
          </button>
        </div>
      </form>
    </Dialog>
  );
}
