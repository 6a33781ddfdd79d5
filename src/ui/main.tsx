import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import example from '../../examples/bouncing-ball.apg.xml?raw';
import { readScene } from '../io/readScene.js';
import { App } from './components/App.js';
import { EditorSession } from '../editor/EditorSession.js';
import { storedKeymap } from './preferences.js';
import './styles.css';

// The editor opens with the bouncing ball, so a new user sees animation at once.
const session = new EditorSession(readScene(example), 'bouncing-ball.apg.xml');
session.setKeymap(storedKeymap());
createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <App session={session} />
  </StrictMode>,
);
